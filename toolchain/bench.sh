#!/usr/bin/env bash
# The algorithm benchmarks (Google Benchmark): medians of 5 repetitions.
# Usage: toolchain/bench.sh [benchmark flags, e.g. --benchmark_filter=Plan]
set -euo pipefail
cd "$(dirname "$0")/.."

toolchain/install-deps.sh host
cmake --preset host-release >/dev/null
cmake --build --preset host-release --target fidseek_benchmarks
build/host-release/tests/benchmarks/fidseek_benchmarks \
  --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@"
