#!/usr/bin/env bash
# The whole test suite, as README's quick start and .ci/run call it:
#   1. install missing Debian packages (toolchain/install-deps.sh),
#   2. host release build + every test (unit, integration over pseudo-terminals, end-to-end),
#   3. host debug build with ASan + UBSan + every test,
#   4. aarch64 cross build, its tests under qemu-aarch64,
#   5. armhf cross build (firmware + tests built, tests under qemu-arm),
#   6. proof that the three fidseek binaries are statically linked.
# Usage: toolchain/test.sh [--quick]   (--quick: host release only, for the edit-test loop)
set -euo pipefail
cd "$(dirname "$0")/.."

quick=0
[[ "${1:-}" == "--quick" ]] && quick=1

section() { printf '\n=== %s\n' "$*"; }
started=$(date +%s)

section "dependencies"
if [[ $quick -eq 1 ]]; then toolchain/install-deps.sh host; else toolchain/install-deps.sh all; fi

presets=(host-release)
[[ $quick -eq 1 ]] || presets+=(host-debug cross-aarch64 cross-armhf)

passed=0
failed=0
for preset in "${presets[@]}"; do
  section "$preset: configure, build, test"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  log="build/$preset/ctest-summary.log"
  status=0
  ctest --preset "$preset" -j2 | tee "$log" || status=$?
  # ctest's closing line: "100% tests passed, 0 tests failed out of N" (or "NN% ... M failed").
  if summary=$(grep -E 'tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -n 1); then
    total=$(sed -E 's/.* out of ([0-9]+).*/\1/' <<<"$summary")
    bad=$(sed -E 's/.*passed, ([0-9]+) tests? failed.*/\1/' <<<"$summary")
    passed=$((passed + total - bad))
    failed=$((failed + bad))
  fi
  if [[ $status -ne 0 ]]; then
    echo "test.sh: $preset: $failed failed"
    echo "test: $passed passed, $failed failed"
    exit "$status"
  fi
done

if [[ $quick -eq 0 ]]; then
  section "static firmware binaries"
  for preset in host-release cross-aarch64 cross-armhf; do
    description=$(file -b "build/$preset/firmware/fidseek")
    echo "$preset: $description"
    if [[ "$description" != *"statically linked"* ]]; then
      echo "test.sh: build/$preset/firmware/fidseek is not statically linked" >&2
      exit 1
    fi
  done
fi

section "all passed in $(( $(date +%s) - started )) s"
echo "test: $passed passed, $failed failed"
