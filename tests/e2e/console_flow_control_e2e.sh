#!/bin/bash
# Ctrl-S during a run, at 80x24 in tmux against fidseek-sim serve --world. With the terminal's
# XON/XOFF flow control on, Ctrl-S stops it taking output, the console's next redraw blocks the
# control loop drawing it, and the run stops on the loop's stall bound (console/terminal_mode.hpp).
# The console turns flow control off, so:
#   1. 'r', then Ctrl-S: the screen keeps redrawing ("run t" advances by >= 1 s in 2 s), the
#      run goes on, and the notice says the key does nothing;
#   2. Ctrl-Q is a key too; 'a' aborts the run, 'q' ends the session with exit 0.
source "$(dirname "$0")/e2e_lib.sh"
e2e_setup e2e-flow-control
export LANG=C.UTF-8
TMUX_SOCKET="$WORK/tmux.sock"
devices="$WORK/robot"

run_clock() { pane | sed -n 's/.*run t \([0-9.]*\) s.*/\1/p' | head -n 1; }

start_serve "$devices"
start_console_in_tmux "$devices" 80 24

# The shared VM pauses every process now and then, and the firmware rightly stops a run on such
# a gap (e2e_lib.sh host_stall): only that is retried, twice at most.
for attempt in 1 2 3; do
  keys r
  wait_for "pane | grep -q RUNNING" 10 || keys r
  wait_for "pane | grep -q RUNNING" 10 || die "'r' did not start a run: $(pane)"
  sleep 1
  keys C-s
  before=$(run_clock)
  sleep 2
  after=$(run_clock)
  if pane | grep -q RUNNING; then
    break
  fi
  host_stall "$(pane)" || die "the run stopped after Ctrl-S: $(pane)"
  echo "flow_control_e2e: a host stall ended the run; starting another"
  ((attempt < 3)) || die "three runs ended on host stalls"
done
[[ -n "$before" && -n "$after" ]] || die "no 'run t' on the screen: $(pane)"
awk -v a="$before" -v b="$after" 'BEGIN { exit !(b - a >= 1.0) }' ||
  die "after Ctrl-S the screen stopped: run t $before s -> $after s in 2 s"
pane | grep -q 'that key does nothing' || die "Ctrl-S was not taken as a key: $(pane)"
echo "flow_control_e2e: Ctrl-S during the run: run t $before s -> $after s in 2 s, still running"

keys C-q
sleep 0.5
pane | grep -Eq 'RUNNING|FINISHED' || die "Ctrl-Q stopped the run: $(pane)"
keys a
wait_for "pane | grep -Eq 'ABORTED|FINISHED'" 10 || die "'a' did not stop the run: $(pane)"
keys q
wait_for "[[ -s '$WORK/fidseek.exit' ]]" 10 || die "'q' did not end the session: $(pane)"
[[ "$(cat "$WORK/fidseek.exit")" == 0 ]] || die "fidseek exited $(cat "$WORK/fidseek.exit")"
echo "flow_control_e2e: passed"
