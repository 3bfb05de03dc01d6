#!/bin/bash
# A sensor on after a finished run, in one console session at 80x24 against fidseek-sim serve
# --world (firmware/tool_over_tube.hpp), as an operator meets it:
#   1. r runs the short mission to its end; the run's summary says whether its last fiducial
#      fired (the arm then holds over that tube);
#   2. serve holds the sensor line on (SIGUSR1) for 3 s, three times this test's stuck-sensor
#      bound ([sensor] stuck_after_s = 1 s):
#      - the last fiducial found: no FAULT, the sensor slot says "on tube", and r is refused
#        with its reason, no run folder opened; p parks the arm, and once the park move's
#        time is over (the servos at 0 rad, plus its 1 s) the line still on is a stuck sensor:
#        FAULT with the driver's cause;
#      - the last fiducial missed: the line on is a stuck sensor at once (FAULT); LAST_TUBE=missed
#        makes the run end so (e2e_console_over_missed_tube);
#   3. the line released (SIGUSR2), the fault clears; q ends the session with exit 0.
source "$(dirname "$0")/e2e_lib.sh"
e2e_setup e2e-over-tube
export LANG=C.UTF-8
TMUX_SOCKET="$WORK/tmux.sock"
devices="$WORK/robot"
serve_err="$devices.serve.err"

stuck_bound_1s
# LAST_TUBE=missed: the robot's layout puts the last tube 10 cm across the track from where it
# stands (a fiducial table typed wrong), so its search looks where it is not, a beam crossing
# the real tube is another reflector to the 8 cm gate, and the run ends with that tube missed:
# the branch where a line on grants no hold. Unset, the run decides (it finds all three).
if [[ "${LAST_TUBE:-}" == missed ]]; then
  sed -i 's/^y_m = \[0.34, 0.32, 0.35\]$/y_m = [0.34, 0.32, 0.45]/' "$CONFIG"
  grep -q '^y_m = \[0.34, 0.32, 0.45\]$' "$CONFIG" || die "could not move the last tube in $CONFIG"
fi

links() { pane | sed -n '2p'; }
stuck_fault() {
  [[ "$(detail)" == *'active for more than 1.000 s without a break: sensor stuck on?'* ]] &&
    header | grep -q FAULT
}

start_serve "$devices"
start_console_in_tmux "$devices" 80 24

# 1. A run to its end.
keys r
wait_for "header | grep -q RUNNING" 10 || die "'r' did not start a run: $(pane)"
wait_for "! header | grep -q RUNNING" 60 || die "the run did not end: $(pane)"
header | grep -q FINISHED || die "the run did not finish: $(pane)"
folder=$(find "$WORK/logs" -mindepth 1 -maxdepth 1 -type d | head -n 1)
last=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["fiducials"][-1]["state"])' \
  "$folder/summary.json") || die "no summary in $folder"
echo "over_tube_e2e: the run finished, its last fiducial $last"
if [[ "${LAST_TUBE:-}" == missed && "$last" != missed ]]; then
  die "the last tube, 10 cm from where the robot looks, was not missed but $last"
fi

# 2. The line held on.
kill -USR1 "$SERVE_PID"
wait_for "grep -q 'sensor .*held=on' '$serve_err'" 5 || die "serve did not hold the sensor on"
if [[ "$last" == intercepted ]]; then
  sleep 3
  header | grep -q FAULT && die "the tool over its tube is shown as a FAULT: $(pane)"
  links | grep -q 'on tube' || die "the sensor slot does not say 'on tube': $(links)"
  before=$(run_folders)
  keys r
  wait_for "pane | grep -q 'start refused: the sensor'" 5 ||
    die "r was not refused with the sensor on over the tube: $(pane)"
  sleep 0.5
  header | grep -q RUNNING && die "r started a run with the sensor on: $(pane)"
  [[ "$(run_folders)" == "$before" ]] || die "the refused r opened a run folder"
  echo "over_tube_e2e: 3 s on over the tube: no FAULT, '$(links | grep -o 'sensor.*')', r refused"
  keys p
  wait_for "pane | grep -q 'arm parking'" 5 || die "'p' did not say it parks: $(pane)"
  wait_for "arm_parked \"\$(last_arm)\"" 20 || die "the servos did not reach the park pose: $(last_arm)"
  # The exemption ends 1 s after the park move's own time; the servos' lag and a host pause
  # may add a little.
  wait_for stuck_fault 5 || die "the line still on after the park is not a stuck-sensor FAULT: $(pane)"
  echo "over_tube_e2e: parked with the line on: $(header | cut -c1-40) / $(detail)"
else
  wait_for stuck_fault 5 || die "a line on after a run that ended off a tube is not a FAULT: $(pane)"
  echo "over_tube_e2e: no tube held: the line on is a FAULT: $(detail)"
fi

# 3. Released.
kill -USR2 "$SERVE_PID"
wait_for "pane | grep -q 'fault cleared'" 5 || die "the fault did not clear: $(pane)"
keys q
wait_for "[[ -s '$WORK/fidseek.exit' ]]" 10 || die "'q' did not end the session: $(pane)"
[[ "$(cat "$WORK/fidseek.exit")" == 0 ]] || die "fidseek exited $(cat "$WORK/fidseek.exit")"
echo "over_tube_e2e: passed"
