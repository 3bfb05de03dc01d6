#!/bin/bash
# fidseek-sim sweep --shard K/N and merge: N = 3 shards of a small sweep (short.toml, all
# methods at 3 cm/s x 3 repetitions = 12 missions: small, as the sanitizer build is slow) merge into exactly the unsharded CSV and
# summary, byte for byte; the shards are disjoint and cover every job; a bad K/N, a missing
# shard and a shard given twice are refused with exit 2 and a message naming the problem.
#   sweep_shards_test.sh FIDSEEK_SIM SCENARIO
set -euo pipefail
sim=$1
scenario=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
sweep=(--scenario "$scenario" sweep --speeds 3 --repetitions 3 --threads 2)
jobs=12  # 4 methods x 1 speed x 3 repetitions

"$sim" "${sweep[@]}" --csv "$d/all.csv" --summary "$d/all.json" 2>/dev/null
for k in 1 2 3; do
  "$sim" "${sweep[@]}" --shard "$k/3" --csv "$d/shard$k.csv" 2>/dev/null
done
"$sim" merge "$d/shard3.runs" "$d/shard1.runs" "$d/shard2.runs" --csv "$d/merged.csv" \
  --summary "$d/merged.json" 2>/dev/null
cmp "$d/all.csv" "$d/merged.csv" || fail "merged CSV differs from the unsharded one"
cmp "$d/all.json" "$d/merged.json" || fail "merged summary differs from the unsharded one"

# Disjoint and covering: the job numbers of the three shard files are 0..11, each once.
awk '$1 == "run" { print $2 }' "$d"/shard*.runs | sort -n > "$d/jobs"
seq 0 $((jobs - 1)) | cmp - "$d/jobs" || fail "shard jobs are not 0..$((jobs - 1)) once each"
# Shard k holds the jobs j with j mod 3 = k - 1.
for k in 1 2 3; do
  awk -v k="$k" '$1 == "run" && $2 % 3 != k - 1 { bad = 1 } END { exit bad }' \
    "$d/shard$k.runs" || fail "shard $k/3 holds a job of another shard"
done
# The shards' own CSV rows are the unsharded rows (same text), split between them, and each
# shard mixes the methods (every third job of method-major order: one repetition of each).
[ "$(tail -n +2 "$d/all.csv" | wc -l)" -eq $((jobs * 3)) ] || fail "expected 3 rows per run"
for k in 1 2 3; do tail -n +2 "$d/shard$k.csv"; done | sort > "$d/shard-rows"
tail -n +2 "$d/all.csv" | sort | cmp - "$d/shard-rows" || fail "shard CSV rows differ"
for k in 1 2 3; do
  [ "$(tail -n +2 "$d/shard$k.csv" | cut -d, -f1 | sort -u | wc -l)" -eq 4 ] ||
    fail "shard $k/3 does not hold all four methods"
done

# Refusals: exit 2 and a message that says what is wrong.
expect_2() {  # expect_2 PATTERN COMMAND...
  local pattern=$1 status=0
  shift
  "$@" > "$d/out" 2>&1 || status=$?
  [ "$status" -eq 2 ] || fail "exit $status, not 2: $*"
  grep -q -- "$pattern" "$d/out" || { cat "$d/out" >&2; fail "no '$pattern' from: $*"; }
}
expect_2 "K must be 1..N (K = 4, N = 3)" "$sim" "${sweep[@]}" --shard 4/3
expect_2 "K must be 1..N (K = 0, N = 3)" "$sim" "${sweep[@]}" --shard 0/3
expect_2 "expected K/N" "$sim" "${sweep[@]}" --shard 2
expect_2 "shard(s) 2/3 missing" "$sim" merge "$d/shard1.runs" "$d/shard3.runs" \
  --csv "$d/x.csv" --summary "$d/x.json"
expect_2 "shard 1/3 given twice" "$sim" merge "$d/shard1.runs" "$d/shard1.runs" \
  "$d/shard2.runs" --csv "$d/x.csv" --summary "$d/x.json"
head -n 4 "$d/shard2.runs" > "$d/cut.runs"  # header + 1 run: shard 2/3 stopped early
expect_2 "missing from $d/cut.runs" "$sim" merge "$d/shard1.runs" "$d/cut.runs" \
  "$d/shard3.runs" --csv "$d/x.csv" --summary "$d/x.json"
echo "ok: 3 shards merge to the unsharded CSV and summary; refusals exit 2"
