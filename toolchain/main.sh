#!/usr/bin/env bash
# The main job on its default, as README's quick start calls it. Until the simulator's paper
# experiment lands, that is the algorithm benchmarks (Google Benchmark, medians of repetitions).
# Usage: toolchain/main.sh [benchmark flags...]
set -euo pipefail
cd "$(dirname "$0")/.."

toolchain/install-deps.sh host
cmake --preset host-release >/dev/null
cmake --build --preset host-release --target fidseek_benchmarks
build/host-release/tests/benchmarks/fidseek_benchmarks \
  --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@"
