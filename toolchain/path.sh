# Puts the built programs on PATH, so the README's commands run as written (`fidseek`,
# `fidseek-sim`, `fidseek-console-demo`). Source it from the top of the tree:
#   source toolchain/path.sh [BUILD_DIR]     # default: build/host-release of this tree
# It builds nothing: `cmake --preset host-release && cmake --build --preset host-release
# --target fidseek fidseek-sim` (or toolchain/main.sh, which builds fidseek-sim) does.
fidseek_build_dir="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build/host-release}"
fidseek_build_dir="$(cd "$fidseek_build_dir" 2>/dev/null && pwd)" || {
  echo "toolchain/path.sh: no build folder ${1:-build/host-release}: build first" \
    "(cmake --preset host-release && cmake --build --preset host-release)" >&2
  return 1 2>/dev/null || exit 1
}
for fidseek_dir in "$fidseek_build_dir/firmware" "$fidseek_build_dir/simulation/cli" \
  "$fidseek_build_dir/console"; do
  case ":$PATH:" in
    *":$fidseek_dir:"*) ;;
    *) PATH="$fidseek_dir:$PATH" ;;
  esac
done
export PATH
for fidseek_program in fidseek fidseek-sim; do
  command -v "$fidseek_program" >/dev/null ||
    echo "toolchain/path.sh: $fidseek_program is not built in $fidseek_build_dir yet" >&2
done
unset fidseek_build_dir fidseek_dir fidseek_program
