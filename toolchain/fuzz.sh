#!/usr/bin/env bash
# Runs one libFuzzer target of tests/fuzz for longer than the suite's replay does.
# Usage: toolchain/fuzz.sh TARGET SECONDS [libFuzzer options...]
#   TARGET: arcos_decoder standard_sip protocol1_decoder protocol2_decoder firmware_config
#           scenario run_log_reader toml_boundary
# Builds the `fuzz` preset (clang, -fsanitize=fuzzer,address,undefined, assertions on) for that
# target only, starts from a copy of the committed corpus and regression inputs in
# build/fuzz/work/TARGET (new inputs stay there, the committed corpus is untouched), and prints
# libFuzzer's last status line: executions and time. A finding is saved as
# build/fuzz/work/TARGET/crash-* and the script exits non-zero.
set -euo pipefail
if [ $# -lt 2 ]; then
  sed -n '3,4p' "$0" >&2
  exit 2
fi
target=$1
seconds=$2
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
fuzz_dir=tests/fuzz
[ -f "$fuzz_dir/${target}_fuzz.cpp" ] || { echo "fuzz.sh: no target '$target' in $fuzz_dir" >&2; exit 2; }
toolchain/install-deps.sh fuzz
cmake --preset fuzz >/dev/null
nice -n 10 cmake --build --preset fuzz --target "fuzz_${target}" >/dev/null
work=build/fuzz/work/$target
mkdir -p "$work/corpus"
cp -n "$fuzz_dir/corpus/$target"/* "$work/corpus/" 2>/dev/null || true
seeds=("$work/corpus")
case "$target" in
  firmware_config | scenario | toml_boundary) seeds+=("$fuzz_dir/regressions/toml") ;;
  *) [ -d "$fuzz_dir/regressions/$target" ] && seeds+=("$fuzz_dir/regressions/$target") ;;
esac
log=$work/fuzz.log
status=0
"build/fuzz/tests/fuzz/fuzz_${target}" -max_total_time="$seconds" -print_final_stats=1 \
  -artifact_prefix="$work/" "$@" "${seeds[@]}" >"$log" 2>&1 || status=$?
grep -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE)' "$log" | tail -1 || true
grep -E 'stat::number_of_executed_units|stat::average_exec_per_sec' "$log" || true
if [ $status -ne 0 ]; then
  echo "fuzz.sh: $target: finding (exit $status); see $log and $work/crash-*" >&2
  exit $status
fi
echo "fuzz.sh: $target: no finding (run bound ${seconds} s)"
