#!/bin/bash
# A sweep killed with SIGKILL keeps the rows of the missions it finished: its CSV is a byte
# prefix of the full run's CSV that ends on a whole line, with at least two runs' rows in it.
#   sweep_kill_test.sh FIDSEEK_SIM SCENARIO
set -euo pipefail
sim=$1
scenario=$2
d=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$d"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
sweep=(--scenario "$scenario" sweep --methods spiral --speeds 1 --repetitions 60 --threads 1)

"$sim" "${sweep[@]}" --csv "$d/full.csv" --summary "$d/full.json" 2>/dev/null
full_lines=$(wc -l < "$d/full.csv")
"$sim" "${sweep[@]}" --csv "$d/killed.csv" --summary "$d/killed.json" 2>/dev/null &
pid=$!
# Wait for the header and two runs (3 rows each), then kill.
for _ in $(seq 1000); do
  [ -f "$d/killed.csv" ] && [ "$(wc -l < "$d/killed.csv")" -ge 7 ] && break
  sleep 0.01
done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
pid=
lines=$(wc -l < "$d/killed.csv")
size=$(stat -c %s "$d/killed.csv")
[ "$lines" -ge 7 ] || fail "only $lines lines before the kill"
[ "$lines" -lt "$full_lines" ] || fail "the sweep finished before the kill: make it longer"
[ "$(tail -c 1 "$d/killed.csv" | od -An -c | tr -d ' ')" = '\n' ] ||
  fail "the killed CSV ends inside a line"
head -c "$size" "$d/full.csv" | cmp - "$d/killed.csv" ||
  fail "the killed CSV's rows differ from the full run's"
echo "ok: killed after $((lines - 1)) of $((full_lines - 1)) rows, all whole and identical"
