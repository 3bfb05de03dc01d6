#!/bin/bash
# A large fidseek-sim sweep as a Slurm job array: one shard per array task, then a merge job
# that waits for all of them (afterok) and writes the unsharded sweep's CSV and summary.
#
#   sbatch --array=1-32 toolchain/sweep-array.sbatch -- --speeds 1 2 3 --repetitions 1000
#
# submits the shards; the first task (or any, once) submits the merge. Everything after `--`
# goes to `fidseek-sim sweep` unchanged (every shard must get the same arguments: the merge
# refuses shards of different sweeps). Settings, as environment variables:
#   FIDSEEK_SIM   the binary (default: fidseek-sim on PATH, else build/host-release/...)
#   SWEEP_DIR     where shards and results go (default: sweep-$SLURM_ARRAY_JOB_ID)
#   SCENARIO      a scenario file (default: the built-in paper scenario)
# Shard K of N writes $SWEEP_DIR/shard-K.csv and shard-K.runs; the merge writes
# $SWEEP_DIR/sweep.csv and sweep-summary.json, byte-identical to an unsharded sweep.
#SBATCH --job-name=fidseek-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=fidseek-sweep-%A_%a.log
set -euo pipefail

sim=${FIDSEEK_SIM:-$(command -v fidseek-sim || echo build/host-release/simulation/cli/fidseek-sim)}
dir=${SWEEP_DIR:-sweep-${SLURM_ARRAY_JOB_ID:?run with sbatch --array=1-N}}
scenario=()
[ -n "${SCENARIO:-}" ] && scenario=(--scenario "$SCENARIO")
[ "${1:-}" = "--" ] && shift
mkdir -p "$dir"

if [ "${FIDSEEK_MERGE:-0}" = 1 ]; then
  # The merge job: every shard finished (afterok), so every .runs file is complete.
  exec "$sim" merge "$dir"/shard-*.runs --csv "$dir/sweep.csv" --summary "$dir/sweep-summary.json"
fi

k=${SLURM_ARRAY_TASK_ID:?run with sbatch --array=1-N}
n=${SLURM_ARRAY_TASK_COUNT:?run with sbatch --array=1-N}
if [ "$k" = "${SLURM_ARRAY_TASK_MIN:-1}" ]; then
  # One merge for the whole array, after every task succeeded.
  sbatch --dependency="afterok:${SLURM_ARRAY_JOB_ID}" --job-name=fidseek-merge \
    --export=ALL,FIDSEEK_MERGE=1,SWEEP_DIR="$dir",FIDSEEK_SIM="$sim" "$0"
fi
exec "$sim" "${scenario[@]}" sweep "$@" --threads "${SLURM_CPUS_PER_TASK:-0}" \
  --shard "$k/$n" --csv "$dir/shard-$k.csv" --runs "$dir/shard-$k.runs"
