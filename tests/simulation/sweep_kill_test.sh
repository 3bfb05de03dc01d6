#!/bin/bash
# A sweep killed with SIGKILL keeps the rows of the missions it finished: its CSV ends on a
# whole run's rows, at least two runs, and is byte for byte the CSV of the same sweep cut to
# the runs it finished.
#   sweep_kill_test.sh FIDSEEK_SIM SCENARIO
set -euo pipefail
sim=$1
scenario=$2
d=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$d"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
sweep=(--scenario "$scenario" sweep --methods spiral --speeds 1 --threads 1)

"$sim" "${sweep[@]}" --repetitions 60 --csv "$d/killed.csv" --summary "$d/killed.json" \
  2>/dev/null &
pid=$!
# Wait for the header and two runs (3 rows each), then kill (up to 2 min: the sanitizer build
# takes ~15 s to start and ~3 s per mission).
for _ in $(seq 6000); do
  [ -f "$d/killed.csv" ] && [ "$(wc -l < "$d/killed.csv")" -ge 7 ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.02
done
kill -9 "$pid" 2>/dev/null || fail "the sweep ended before the kill"
wait "$pid" 2>/dev/null || true
pid=
lines=$(wc -l < "$d/killed.csv")
size=$(stat -c %s "$d/killed.csv")
[ "$lines" -ge 7 ] || fail "only $lines lines before the kill"
[ "$(tail -c 1 "$d/killed.csv" | od -An -c | tr -d ' ')" = '\n' ] ||
  fail "the killed CSV ends inside a line"
# A run's rows are written together: whole runs only (3 fiducials, 3 rows each).
[ $(((lines - 1) % 3)) -eq 0 ] || fail "$((lines - 1)) rows is not whole runs of 3"
runs=$(((lines - 1) / 3))
[ "$runs" -lt 60 ] || fail "the sweep finished before the kill: make it longer"
# Repetition r's world does not depend on how many follow it: the same sweep cut to the runs
# the killed one finished writes exactly its bytes.
"$sim" "${sweep[@]}" --repetitions "$runs" --csv "$d/full.csv" --summary "$d/full.json" \
  2>/dev/null
cmp "$d/full.csv" "$d/killed.csv" || fail "the killed CSV's rows differ from a full run's"
echo "ok: killed after $runs of 60 runs, every row whole and identical"
