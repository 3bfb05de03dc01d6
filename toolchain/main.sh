#!/usr/bin/env bash
# The main job on its default, as README's quick start calls it: the paper's simulated
# experiment (every tool-down method, 1 to 3 cm/s, 30 repetitions, the paper's world and the hard
# one) with its plots and report in out/paper/ (comparison.md, report.md, fig4a-intercepted.png,
# fig4b-search-time.png, fig3c-convergence.png, runs.csv, summary.json), then the 6DOF study in
# out/paper/tilt/ (--no-tilt skips it). The simulator stands in for the robot.
# Usage: toolchain/main.sh [fidseek-sim paper options, e.g. --output DIR]
set -euo pipefail
cd "$(dirname "$0")/.."

toolchain/install-deps.sh host
cmake --preset host-release >/dev/null
cmake --build --preset host-release --target fidseek-sim
build/host-release/simulation/cli/fidseek-sim paper "$@"
