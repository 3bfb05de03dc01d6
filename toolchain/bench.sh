#!/usr/bin/env bash
# The benchmarks (Google Benchmark), medians of 5 repetitions: the core against its naive
# twin, plans with the kinematic planner, and the paper's 180-mission sweep.
# Usage: toolchain/bench.sh [benchmark flags, e.g. --benchmark_filter=Plan]
set -euo pipefail
cd "$(dirname "$0")/.."

toolchain/install-deps.sh host
cmake --preset host-release >/dev/null
cmake --build --preset host-release --target fidseek_benchmarks fidseek_simulation_benchmarks
for bench in fidseek_benchmarks fidseek_simulation_benchmarks; do
  build/host-release/tests/benchmarks/$bench \
    --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@"
done
