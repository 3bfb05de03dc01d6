#!/bin/bash
# (b) The operator console in tmux, as an operator uses it: fidseek without --headless against
# fidseek-sim serve --world in a 100x30 UTF-8 pane; 'r' starts a run, the fiducial table fills
# in (capture-pane), SPACE is the e-stop: the emulator must hold the E_STOP within 200 ms of the
# key press (serve's status lines, CLOCK_MONOTONIC on both sides), and the world's base must be
# at rest within that plus its braking time v / a. 'q' ends the session with exit 0 and the
# run's log is intact.
source "$(dirname "$0")/e2e_lib.sh"
e2e_setup e2e-console
export LANG=C.UTF-8
TMUX_SOCKET="$WORK/tmux.sock"
devices="$WORK/robot"
serve_err="$devices.serve.err"
speed_m_s=0.03
brake_s=$(awk -v v=$speed_m_s 'BEGIN { print v / 0.3 }')  # paper.toml base acceleration 0.3 m/s^2

# True when the last base status line of serve says the base is moving under a setpoint.
base_moving() { grep ' base ' "$serve_err" | tail -n 1 | grep -q 'e_stop=off.*setpoint_v_m_s=0.0300.*rest=no'; }

start_serve "$devices"
start_console_in_tmux "$devices" 100 30
pane >"$WORK/idle.txt"
[[ "$(grep -Ec '^ +[0-9]+ +[0-9.]+ +[0-9.]+ pending ' "$WORK/idle.txt")" -eq 3 ]] || die "the table does not list 3 pending fiducials"
grep -q 'base connected' "$WORK/idle.txt" && grep -q 'arm connected' "$WORK/idle.txt" ||
  die "the console does not show the links up"

keys r
wait_for "pane | grep -q RUNNING" 10 || die "'r' did not start a run: $(pane)"
wait_for "pane | grep -Eq '^ +[0-9]+ +[0-9.]+ +[0-9.]+ found +[0-9.]+ +[0-9.]+'" 40 ||
  die "no fiducial was found in the table: $(pane)"
pane >"$WORK/found.txt"
found=$(grep -Ec '^ +[0-9]+ +[0-9.]+ +[0-9.]+ found ' "$WORK/found.txt")
echo "e2e_console: the table shows $found fiducial(s) found while the run goes on:"
grep -E '^ +# +x m|^ +[0-9]+ +[0-9.]+ +[0-9.]+ ' "$WORK/found.txt" | cut -c1-41

measured=""
for attempt in 1 2 3; do
  if ! wait_for base_moving 15; then
    # The run may have ended (all found) before the key: start another one (the base is away
    # from the start now: the second r confirms it may start from there).
    pane | grep -q RUNNING || { keys r; sleep 0.5; keys r; }
    wait_for base_moving 15 || die "the base never moved for the e-stop: $(pane)"
  fi
  result="$(python3 "$E2E_DIR/estop_latency.py" "$TMUX_SOCKET" "$serve_err")" ||
    die "the e-stop measurement failed"
  gap=$(json_field <(echo "$result") max_gap_s)
  echo "e2e_console: e-stop attempt $attempt: $result"
  if awk -v g="$gap" 'BEGIN { exit !(g > 0.05) }'; then
    echo "e2e_console: the host paused ${gap} s during the measurement; measuring again"
    wait_for "pane | grep -q E-STOP" 5
    # A new run moves the base again: reset the latch (x, y), then r twice (start pose).
    keys x; sleep 0.5; keys y; sleep 1; keys r; sleep 0.5; keys r
    continue
  fi
  measured="$result"
  break
done
[[ -n "$measured" ]] || die "every e-stop measurement was disturbed by host pauses"
ack=$(json_field <(echo "$measured") ack_s)
rest=$(json_field <(echo "$measured") rest_s)
[[ "$ack" != None ]] || die "the emulator never saw the E_STOP"
[[ "$rest" != None ]] || die "the world's base did not come to rest"
awk -v a="$ack" 'BEGIN { exit !(a <= 0.2) }' || die "E_STOP reached the emulator after ${ack} s"
awk -v r="$rest" -v b="$brake_s" 'BEGIN { exit !(r <= 0.2 + b) }' ||
  die "the base came to rest after ${rest} s (bound 0.2 s + ${brake_s} s braking)"
echo "e2e_console: E_STOP held by the emulator ${ack} s after the key, base at rest after ${rest} s"
wait_for "pane | grep -q E-STOP" 5 || die "the console does not show the e-stop: $(pane)"
pane >"$WORK/estop.txt"

keys q
wait_for "[[ -s '$WORK/fidseek.exit' ]]" 10 || { keys y; wait_for "[[ -s '$WORK/fidseek.exit' ]]" 10; } ||
  die "'q' did not end the session: $(pane)"
[[ "$(cat "$WORK/fidseek.exit")" == 0 ]] || die "fidseek exited $(cat "$WORK/fidseek.exit")"
grep -q 'session ended (operator quit)' "$WORK/fidseek.err" || die "no 'session ended' message"
# stderr is the console's terminal: a line written there during the session lands in the middle
# of the ncurses screen (this test sends it to a file, an operator's tty does not).
written="$(grep -E '^fidseek: (running|finished|aborted|emergency-stop|signalled|device-fault|mission-fault|loop-stalled|timed-out|warning)' "$WORK/fidseek.err")" &&
  die "the firmware wrote on the console's terminal during the session: $written"

for folder in "$WORK"/logs/*/; do
  method=$(sed -n '1s/.* method \([a-z]*\) .*/\1/p' "$folder/events.log")
  check="$(python3 "$E2E_DIR/check_run_log.py" "$folder" --method "$method" --stopped)" ||
    die "run log $folder"
  outcome=$(json_field "$folder/summary.json" outcome)
  [[ "$outcome" == emergency-stop ]] || die "the run's summary says $outcome, not emergency-stop"
  echo "e2e_console: run log $(basename "$folder"): $check outcome=$outcome"
done
echo "e2e_console: passed"
