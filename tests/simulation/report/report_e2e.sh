#!/bin/bash
# fidseek-sim report against a real run: the firmware flies the short mission (stochastic,
# 3 cm/s) against fidseek-sim serve --world --truth-dir, then
#   (a) the run's report: report.md complete, PNG + SVG figures, and the figures' data checked
#       against the log by check_report_data.py (hits, points, e_i, t_i, path, jitter
#       recomputed there from events.log, config.toml, summary.json and the scenario);
#   (b) the same run killed: summary.json gone and events.log cut inside a line, as SIGKILL
#       during a write leaves it: a report of what it holds, marked INCOMPLETE, data checked;
#   (c) a batch over both: the table and the box plots;
#   (d) a log of another format version, and one without a header: refused with a message
#       naming the version this reader needs.
source "$(dirname "$0")/../../e2e/e2e_lib.sh"
source "$(dirname "$0")/../../e2e/headless_run_lib.sh"
e2e_setup report-e2e
HERE="$(cd "$(dirname "$0")" && pwd)"

headless_run report_e2e "$WORK/run" stochastic --truth-dir "{run}/logs"
run="$RUN"
[[ $RUN_RC -eq 0 ]] || die "fidseek exited $RUN_RC: $(cat "$run.summary.json")"
folder="$(json_field "$run.summary.json" run_folder)"
[[ -f "$run/logs/world-truth.txt" ]] || die "serve --truth-dir wrote no world-truth.txt"

# (a) the complete run
"$FIDSEEK_SIM" report "$folder" --output "$WORK/report" 2>"$WORK/report.err" ||
  die "report of the complete run failed: $(cat "$WORK/report.err")"
for f in topdown searches timing; do
  for ext in png svg; do
    [[ -s "$WORK/report/$f.$ext" ]] || die "report has no $f.$ext"
  done
done
grep -q '^\*\*Complete\*\* run log' "$WORK/report/report.md" || die "report not marked complete"
grep -q 'reproduces all [0-9]* logged events bit for bit' "$WORK/report/report.md" ||
  die "the replay does not reproduce the log: $(grep '^Replay' "$WORK/report/report.md")"
grep -q "From \`$run/logs/world-truth.txt\`" "$WORK/report/report.md" ||
  die "the report did not overlay the world's truth"
checked="$(python3 "$HERE/check_report_data.py" "$folder" "$WORK/report" \
  --truth "$run/logs/world-truth.txt" --scenario "$SCENARIO")" || die "complete run's data"
echo "report_e2e: (a) $checked"

# (b) killed: no summary, events.log cut in the middle of a line about 60 % in
killed="$WORK/killed/$(basename "$folder")-killed"
mkdir -p "$killed"
cp "$folder/events.log" "$folder/config.toml" "$killed/"
size=$(stat -c %s "$killed/events.log")
cut=$(python3 -c "import sys; d=open(sys.argv[1],'rb').read(); n=d.index(b'\n', int(len(d)*0.6)); print(n - 20)" "$killed/events.log")
truncate -s "$cut" "$killed/events.log"
"$FIDSEEK_SIM" report "$killed" --output "$WORK/killed-report" 2>"$WORK/killed.err" ||
  die "report of the killed run failed: $(cat "$WORK/killed.err")"
grep -q '^\*\*INCOMPLETE run log\*\*' "$WORK/killed-report/report.md" || die "killed run not marked incomplete"
grep -q 'events.log ends inside a line' "$WORK/killed-report/report.md" || die "the cut line is not named"
grep -q 'no summary.json' "$WORK/killed-report/report.md" || die "the missing summary is not named"
[[ -s "$WORK/killed-report/topdown.png" ]] || die "killed run: no top-down figure"
checked="$(python3 "$HERE/check_report_data.py" "$killed" "$WORK/killed-report")" || die "killed run's data"
echo "report_e2e: (b) cut at byte $cut of $size: $checked"

# (c) batch
"$FIDSEEK_SIM" report "$folder" "$killed" --output "$WORK/batch" 2>"$WORK/batch.err" ||
  die "batch report failed: $(cat "$WORK/batch.err")"
[[ -s "$WORK/batch/batch.png" && -s "$WORK/batch/batch.svg" ]] || die "batch: no box plots"
[[ -s "$WORK/batch/$(basename "$folder")/report.md" ]] || die "batch: no per-run report"
rows=$(grep -c '^| \[' "$WORK/batch/report.md")
[[ $rows -eq 2 ]] || die "batch table has $rows run rows, expected 2"
grep -q '| \*\*incomplete\*\* |' "$WORK/batch/report.md" || die "batch: the killed run is not marked"
# the box of intercepted-per-run: two runs, its mean the mean of their intercepted counts
full=$(grep -c '^E [0-9]* [^ ]* intercepted ' "$folder/events.log")
part=$(head -c "$cut" "$killed/events.log" | grep -c '^E [0-9]* [^ ]* intercepted ')
python3 - "$WORK/batch/batch-intercepted.dat" "$full" "$part" <<'PY' || die "batch box data"
import sys
rows = [l.split() for l in open(sys.argv[1]) if not l.startswith("#")]
full, part = int(sys.argv[2]), int(sys.argv[3])
assert len(rows) == 1 and rows[0][1] == "stochastic", rows
count, mean, lo, hi = int(rows[0][9]), float(rows[0][8]), float(rows[0][3]), float(rows[0][7])
assert count == 2 and abs(mean - (full + part) / 2) < 1e-12 and lo == min(full, part) and hi == max(full, part), rows
PY
echo "report_e2e: (c) batch of 2 runs: intercepted $full and $part"

# (d) other versions
future="$WORK/future/run"
mkdir -p "$future" && cp "$folder/config.toml" "$future/"
sed '1s/ run log v2: / run log v7: /' "$folder/events.log" >"$future/events.log"
if "$FIDSEEK_SIM" report "$future" --output "$WORK/future-report" 2>"$WORK/future.err"; then
  die "a v7 log was reported"
fi
grep -q 'run log v7 (written by fidseek [0-9.]*); this fidseek-sim [0-9.]* reads run log v2' "$WORK/future.err" ||
  die "v7 message: $(cat "$WORK/future.err")"
old="$WORK/old/run"
mkdir -p "$old" && tail -n +2 "$folder/events.log" >"$old/events.log"
if "$FIDSEEK_SIM" report "$old" --output "$WORK/old-report" 2>"$WORK/old.err"; then
  die "a log without a header was reported"
fi
grep -q 'is not a fidseek run log header.*reads run log v2' "$WORK/old.err" || die "headerless message: $(cat "$WORK/old.err")"
echo "report_e2e: (d) $(head -c 160 "$WORK/future.err")"
echo "report_e2e: passed"
