#!/usr/bin/env bash
# Installs the Debian 12 packages fidseek needs to build, cross-build and test.
# Idempotent: packages already present are skipped, so it costs ~1 s on a ready machine.
# Usage: toolchain/install-deps.sh [host|cross|fuzz|all]   (default: all)
set -euo pipefail

what=${1:-all}

host_pkgs=(
  build-essential cmake ninja-build pkg-config git file
  libeigen3-dev catch2 libserialport-dev libncurses-dev
  libbenchmark-dev libcli11-dev libtomlplusplus-dev
  gnuplot-nox tmux socat python3
  stress-ng  # toolchain/rt-bench.sh: the CPU load beside the SIL mission
)
# toolchain/fuzz.sh: clang with libFuzzer and the sanitizer runtimes (the suite itself needs none).
fuzz_pkgs=(clang libclang-rt-14-dev)
cross_pkgs=(
  crossbuild-essential-arm64 crossbuild-essential-armhf qemu-user
  libserialport-dev:arm64 libncurses-dev:arm64
  libserialport-dev:armhf libncurses-dev:armhf
)

case "$what" in
  host) wanted=("${host_pkgs[@]}") ;;
  cross) wanted=("${cross_pkgs[@]}") ;;
  fuzz) wanted=("${fuzz_pkgs[@]}") ;;
  all) wanted=("${host_pkgs[@]}" "${cross_pkgs[@]}") ;;
  *) echo "install-deps.sh: unknown set '$what' (expected host, cross, fuzz or all)" >&2; exit 2 ;;
esac

sudo=()
if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi

if [[ "$what" == cross || "$what" == all ]]; then
  for arch in arm64 armhf; do
    dpkg --print-foreign-architectures | grep -qx "$arch" || "${sudo[@]}" dpkg --add-architecture "$arch"
  done
fi

missing=()
for pkg in "${wanted[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$pkg")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps.sh: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
