#!/bin/bash
# The operator console at 80x24 in tmux against fidseek-sim serve --world, as an operator who
# presses nothing during a run:
#   1. idle: the header's session clock advances with no key pressed; the screen names the
#      state, found/total and the configuration file;
#   2. 'r', then no key: the run's clock ("run t", mission time) and the fiducial table advance
#      (console_clock.py: the displayed clock never lags the wall clock by more than 0.3 s =
#      the 200 ms asked for + the 0.1 s display rounding);
#   3. SPACE: E-STOP LATCHED on screen, and for 30 s the emulator's status lines never show
#      motors=on (no reconnect + ENABLE by itself); 'r' during the latch is refused;
#   4. 'x' then 'y': the emulator sees motors=on, e_stop=off with a zero setpoint and the
#      world's base stays at rest (a reset never moves); 'q' ends the session with exit 0.
# LATCH_HOLD_S overrides the 30 s hold (the issue's figure).
source "$(dirname "$0")/e2e_lib.sh"
e2e_setup e2e-latch
export LANG=C.UTF-8
TMUX_SOCKET="$WORK/tmux.sock"
devices="$WORK/robot"
serve_err="$devices.serve.err"
hold_s="${LATCH_HOLD_S:-30}"

last_base() { grep ' base ' "$serve_err" | tail -n 1; }
# The shared VM pauses every process for 100-350 ms now and then, and the firmware rightly
# stops a run on such a gap (e2e_lib.sh host_stall); the short mission may also finish before
# the e-stop. Only those are retried: r again (twice: the base is off its start now, the second
# r confirms it may start there).
stalls=0
ensure_running() {
  pane | grep -q RUNNING && return 0
  { host_stall "$(pane)" || pane | grep -q FINISHED; } ||
    die "the run ended, not by a host stall nor finished: $(pane)"
  stalls=$((stalls + 1))
  ((stalls <= 4)) || die "more than 4 runs ended before the test could use them"
  echo "latch_e2e: the run ended (host stall or finished); starting another"
  keys r; sleep 0.5; pane | grep -q RUNNING || keys r
  wait_for "pane | grep -q RUNNING" 10 || die "r did not start another run: $(pane)"
}

start_serve "$devices"
start_console_in_tmux "$devices" 80 24

# 1. Idle.
first=$(session_clock)
sleep 1
second=$(session_clock)
awk -v a="$first" -v b="$second" 'BEGIN { exit !(b - a >= 0.5) }' ||
  die "the idle screen's session clock did not advance without a key: $first -> $second"
pane | grep -q 'found 0/3' || die "no found/total on the idle screen: $(pane)"
pane | grep -q "config .*short.fidseek.toml" || die "the configuration file is not shown: $(pane)"
echo "latch_e2e: idle screen advances by itself (session $first s -> $second s)"

# 2. A run, no key pressed.
keys r
wait_for "pane | grep -q RUNNING" 10 || die "'r' did not start a run: $(pane)"
# This shared VM pauses every process for 100-250 ms now and then (short.fidseek.toml): a
# window with such a pause is measured again, up to three 3 s windows while the run lasts.
most_tables=0  # the fiducial table's distinct contents in the busiest window
for attempt in 1 2 3 4 5; do
  ensure_running
  clock="$(python3 "$E2E_DIR/console_clock.py" "$TMUX_SOCKET" 3)" || die "console_clock.py failed"
  echo "latch_e2e: during the run, no key, window $attempt: $clock"
  spread=$(json_field <(echo "$clock") lag_spread_s)
  tables=$(json_field <(echo "$clock") table_states)
  [[ "$spread" != None ]] || die "no 'run t' on the screen during the run: $(pane)"
  ((tables > most_tables)) && most_tables=$tables
  awk -v s="$spread" 'BEGIN { exit !(s <= 0.3) }' && ((most_tables >= 2)) && break
done
awk -v s="$spread" 'BEGIN { exit !(s <= 0.3) }' ||
  die "the run's clock on screen lagged by up to ${spread} s beyond its redraw (limit 0.3 s)"
((most_tables >= 2)) || die "the fiducial table did not change during any 3 s window of the run"
pane | grep -q "log .*stochastic" || die "the run folder is not shown: $(pane)"

# 3. The e-stop latches.
for attempt in 1 2 3 4; do
  ensure_running
  wait_for "last_base | grep -q 'motors=on.*rest=no'" 15 && pane | grep -q RUNNING && break
done
last_base | grep -q 'motors=on.*rest=no' || die "the base never moved: $(pane)"
keys Space
wait_for "pane | grep -q 'E-STOP LATCHED'" 5 || die "no E-STOP LATCHED on screen: $(pane)"
wait_for "last_base | grep -q 'motors=off e_stop=on'" 5 || die "the emulator never held the E_STOP"
mark=$(grep -c '' "$serve_err")
echo "latch_e2e: e-stop latched; holding ${hold_s} s without a key"
sleep "$((hold_s / 2))"
runs=$(ls -d "$WORK"/logs/*/ | wc -l)
keys r  # refused while latched
sleep 1
pane | grep -q 'E-STOP LATCHED' || die "the latch did not hold after r: $(pane)"
sleep "$((hold_s - hold_s / 2 - 1))"
on=$(tail -n "+$((mark + 1))" "$serve_err" | grep ' base ' | grep -c 'motors=on')
[[ "$on" == 0 ]] || die "motors came on during the latch: $(tail -n "+$((mark + 1))" "$serve_err" | grep ' base ')"
pane | grep -q 'E-STOP LATCHED' || die "the screen lost the latch: $(pane)"
[[ "$(ls -d "$WORK"/logs/*/ | wc -l)" == "$runs" ]] || die "'r' during the latch started a run"
echo "latch_e2e: ${hold_s} s latched: no motors=on line at the emulator, 'r' refused"

# 4. The reset, confirmed, moves nothing.
keys x
wait_for "pane | grep -q 'RESET E-STOP?'" 5 || die "x did not ask for confirmation: $(pane)"
mark=$(grep -c '' "$serve_err")
keys y
wait_for "last_base | grep -q 'motors=on e_stop=off setpoint_v_m_s=0.0000'" 5 ||
  die "the reset did not re-enable the motors: $(last_base)"
sleep 2
moved=$(tail -n "+$((mark + 1))" "$serve_err" | grep ' base ' | grep -vc 'setpoint_v_m_s=0.0000.*rest=yes')
[[ "$moved" == 0 ]] || die "the base moved after the reset: $(tail -n "+$((mark + 1))" "$serve_err" | grep ' base ')"
pane | grep -q 'E-STOP LATCHED' && die "the screen still says latched after the reset: $(pane)"
echo "latch_e2e: reset: motors on, setpoint 0, base at rest for 2 s"

keys q
wait_for "[[ -s '$WORK/fidseek.exit' ]]" 10 || die "'q' did not end the session: $(pane)"
[[ "$(cat "$WORK/fidseek.exit")" == 0 ]] || die "fidseek exited $(cat "$WORK/fidseek.exit")"
echo "latch_e2e: passed"
