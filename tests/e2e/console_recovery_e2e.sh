#!/bin/bash
# The operator's recovery actions, in one console session at 80x24 against fidseek-sim serve
# --world, as an operator does them:
#   1. idle for 3 s before any run: the screen keeps redrawing (session clock), the base stays
#      at rest at the emulator;
#   2. a second run without returning to start: r, the base drives >= 3 cm, a aborts; r again is
#      refused with its reason readable in full on screen (the log pane wraps it) and starts no
#      run; a second r confirms and starts one from there; a aborts it;
#   3. p parks the arm: the emulated servos (serve's arm lines, the positions they report) come
#      to rest with every joint at 0 rad (+- 0.02 rad: the scenario's joint-zero errors are
#      0.5 deg = 0.009 rad), having not been there before;
#   4. a stuck sensor: serve holds the sensor line on (SIGUSR1); after the configured bound
#      ([sensor] stuck_after_s, 1 s in this test's copy of the configuration) the header says
#      FAULT and the detail rows show the cause in whole words, "sensor stuck on?"; the line
#      released (SIGUSR2), the console says the fault cleared and leaves FAULT;
#   5. q ends the session with exit 0.
# Nothing here retries: step 2 accepts a run that a host pause stopped before the abort
# (e2e_lib.sh host_stall) once the base has moved, which is all the refusal needs.
source "$(dirname "$0")/e2e_lib.sh"
e2e_setup e2e-recovery
export LANG=C.UTF-8
TMUX_SOCKET="$WORK/tmux.sock"
devices="$WORK/robot"
serve_err="$devices.serve.err"

stuck_bound_1s  # the test's own copy of the configuration

last_base() { grep ' base ' "$serve_err" | tail -n 1; }
base_x() { sed -n 's/.* x_m=\([-0-9.]*\) .*/\1/p' <<<"$1"; }

start_serve "$devices"
start_console_in_tmux "$devices" 80 24
start_x=$(base_x "$(last_base)")
[[ -n "$start_x" ]] || die "no base status line from serve"

# 1. Idle before any run.
first=$(session_clock)
sleep 3
second=$(session_clock)
awk -v a="$first" -v b="$second" 'BEGIN { exit !(b - a >= 2.5) }' ||
  die "the idle screen did not keep redrawing: session $first s -> $second s after 3 s"
grep ' base ' "$serve_err" | grep -q 'rest=no' && die "the base moved while idle: $(last_base)"
echo "recovery_e2e: 3 s idle: session clock $first s -> $second s, base at rest"

# 2. A second run without returning to start.
keys r
wait_for "pane | grep -q RUNNING" 10 || die "'r' did not start a run: $(pane)"
# serve prints the base's line on changes only: moving, then 1.5 s at 3 cm/s = 4.5 cm.
wait_for "last_base | grep -q 'motors=on.*rest=no'" 10 || die "the base did not drive: $(last_base)"
sleep 1.5
keys a
wait_for "! header | grep -q RUNNING" 5 || die "'a' did not end the run: $(pane)"
if host_stall "$(pane)"; then
  echo "recovery_e2e: the run ended on a host pause before the abort; the refusal needs no more"
else
  header | grep -q ABORTED || die "the header does not say ABORTED after a: $(header)"
  header | grep -q FAULT && die "an operator abort is shown as a FAULT: $(pane)"
fi
wait_for "last_base | grep -q 'setpoint_v_m_s=0.0000.*rest=yes'" 5 ||
  die "the base did not stop after the abort"
away=$(awk -v x="$(base_x "$(last_base)")" -v s="$start_x" 'BEGIN { printf "%.3f", x - s }')
awk -v a="$away" 'BEGIN { exit !(a >= 0.03) }' || die "the base drove only $away m before the abort"
before=$(run_folders)
keys r
wait_for "pane | grep -q 'start refused'" 5 || die "a run away from the start was not refused: $(pane)"
# The reason is on screen in full: its last words are there too, not cut at the pane's edge.
pane | grep -q 'if it is back' || die "the refusal is cut: $(pane)"
sleep 0.5
header | grep -q RUNNING && die "the refused r started a run: $(pane)"
[[ "$(run_folders)" == "$before" ]] || die "the refused r opened a run folder"
echo "recovery_e2e: base ${away} m past its start: r refused, reason on screen:"
pane | grep -A3 'start refused' | sed 's/.*│ *//; s/^/    /'
keys r
wait_for "header | grep -q RUNNING" 10 || die "the second r did not confirm the start: $(pane)"
[[ "$(run_folders)" == "$((before + 1))" ]] || die "the confirmed run has no run folder"
keys a
wait_for "! header | grep -q RUNNING" 5 || die "'a' did not end the confirmed run: $(pane)"
echo "recovery_e2e: a second r within 10 s confirmed it: the run started from there"

# 3. Park the arm.
wait_for "last_arm | grep -q 'moving=no'" 10 || die "the arm did not come to rest: $(last_arm)"
arm_parked "$(last_arm)" && die "the arm was already at the park pose: the test would prove nothing"
keys p
wait_for "pane | grep -q 'arm parking'" 5 || die "'p' did not say it parks: $(pane)"
wait_for "arm_parked \"\$(last_arm)\"" 20 || die "the servos did not reach the park pose: $(last_arm)"
echo "recovery_e2e: p: the servos at rest at the park pose: $(last_arm | sed 's/.*joints_rad=//')"

# 4. A stuck sensor.
kill -USR1 "$SERVE_PID"
wait_for "grep -q 'sensor .*held=on' '$serve_err'" 5 || die "serve did not hold the sensor on"
# The bound is 1 s; the FAULT with its cause on the two detail rows, whole words on each.
wait_for "[[ \"\$(detail)\" == *'active for more than 1.000 s without a break: sensor stuck on?'* ]]" 5 ||
  die "the detail rows do not show the stuck sensor's cause: $(detail)"
header | grep -q FAULT || die "a stuck sensor is not a FAULT in the header: $(header)"
echo "recovery_e2e: sensor held on: $(header | cut -c1-40) / $(detail)"
kill -USR2 "$SERVE_PID"
# "sensor reads off again: sensor fault cleared" (the log pane may wrap it before "fault").
wait_for "pane | grep -q 'fault cleared'" 5 || die "the fault did not clear: $(pane)"
pane | grep -q 'sensor reads off again' || die "the log does not say why it cleared: $(pane)"
header | grep -q FAULT && die "the header still says FAULT after the sensor reads off: $(pane)"
echo "recovery_e2e: sensor released: fault cleared, $(header | cut -c1-30)"

keys q
wait_for "[[ -s '$WORK/fidseek.exit' ]]" 10 || die "'q' did not end the session: $(pane)"
[[ "$(cat "$WORK/fidseek.exit")" == 0 ]] || die "fidseek exited $(cat "$WORK/fidseek.exit")"
echo "recovery_e2e: passed"
