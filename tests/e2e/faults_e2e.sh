#!/bin/bash
# (c) The simulator killed (SIGKILL) in the middle of a headless run: fidseek must stop with a
# message naming the device it lost, exit 1 (not completed), leave the base-stop and fault
# records in its log and a log that reads cleanly up to the last event. fidseek --headless --run
# ends on a device fault by design (firmware/README.md: any device fault -> safe stop -> the run
# closes), so "reconnects" is shown as the operator would do it: serve restarted on the same
# --link-dir paths, the same command line runs a new mission to completion.
source "$(dirname "$0")/e2e_lib.sh"
e2e_setup e2e-faults
devices="$WORK/robot"

run_fidseek() {  # $1: log dir, $2: output prefix; background, sets FIDSEEK_PID
  timeout 120 "$FIDSEEK" --headless --run --config "$CONFIG" --pioneer-port "$devices/pioneer" \
    --cyton-port "$devices/cyton" --sensor-socket "$devices/sensor.sock" --log-dir "$1" \
    --speed 3 >"$2.summary.json" 2>"$2.fidseek.err" &
  FIDSEEK_PID=$!
  STARTED_PIDS+=("$FIDSEEK_PID")
}

# 1. Kill the simulator once the first fiducial has been intercepted (the run is under way).
killed_ok=0
for attempt in 1 2 3; do
  start_serve "$devices"
  run_fidseek "$WORK/killed-$attempt" "$WORK/killed-$attempt"
  wait_for "grep -qs ' intercepted ' '$WORK'/killed-$attempt/*/events.log ||
    ! kill -0 $FIDSEEK_PID 2>/dev/null" 30 || die "no interception within 30 s"
  if ! kill -0 "$FIDSEEK_PID" 2>/dev/null; then  # the run ended before the kill
    wait "$FIDSEEK_PID"
    stop_serve
    summary="$WORK/killed-$attempt.summary.json"
    reason="$(json_field "$summary" reason) $(json_field "$summary" outcome)"
    host_stall "$reason" || die "the run ended before the kill: $reason"
    echo "e2e_faults: attempt $attempt was stopped by a host pause first ($reason); again"
    continue
  fi
  kill -KILL "$SERVE_PID"
  killed_at=$(date +%s.%N)
  wait "$SERVE_PID" 2>/dev/null
  SERVE_PID=""
  wait_for "! kill -0 $FIDSEEK_PID 2>/dev/null" 10 || die "fidseek still runs 10 s after the kill"
  wait "$FIDSEEK_PID"
  rc=$?
  stopped_after=$(awk -v a="$killed_at" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
  summary="$WORK/killed-$attempt.summary.json"
  reason="$(json_field "$summary" reason) $(json_field "$summary" outcome)"
  if host_stall "$reason"; then  # the host paused us before the kill: not the fault under test
    echo "e2e_faults: attempt $attempt was stopped by a host pause first ($reason); again"
    continue
  fi
  killed_ok=1
  break
done
[[ $killed_ok -eq 1 ]] || die "every attempt was stopped by a host pause before the kill"
err="$WORK/killed-$attempt.fidseek.err"
[[ $rc -eq 1 ]] || die "fidseek exited $rc after losing the simulator (expected 1)"
[[ "$(json_field "$summary" outcome)" == device-fault ]] ||
  die "the summary says $(json_field "$summary" outcome), not device-fault"
message="$(grep -E '^fidseek: device-fault: ' "$err")" || die "no device-fault message on stderr"
device="$(echo "$message" | sed -nE 's/^fidseek: device-fault: (base|arm|sensor):.*/\1/p')"
[[ -n "$device" ]] || die "the message does not name the device: $message"
echo "e2e_faults: fidseek stopped ${stopped_after} s after the kill: $message"
folder="$(json_field "$summary" run_folder)"
check="$(python3 "$E2E_DIR/check_run_log.py" "$folder" --method stochastic --stopped --min-intercepted 1)" ||
  die "the killed run's log"
grep -Eq "^F [0-9]+ [0-9.e-]+ $device " "$folder/events.log" || die "no fault record for $device"
# The safe stop's note says what it could do: with the simulator gone, STOP cannot be sent.
stop_note="$(grep -E '^N [0-9]+ [0-9.e-]+ stop \(device-fault\): ' "$folder/events.log" | cut -d' ' -f4-)" ||
  die "no safe-stop record after the fault"
echo "e2e_faults: killed run's log: $check; fault record for $device; safe stop: $stop_note"

# 2. The simulator restarted on the same paths: the same command completes a new mission.
for attempt in 1 2 3; do
  start_serve "$devices"
  run_fidseek "$WORK/again-$attempt" "$WORK/again-$attempt"
  wait "$FIDSEEK_PID"
  rc=$?
  stop_serve
  summary="$WORK/again-$attempt.summary.json"
  reason="$(json_field "$summary" reason 2>/dev/null) $(json_field "$summary" outcome 2>/dev/null)"
  if [[ $rc -ne 0 ]] && host_stall "$reason"; then
    echo "e2e_faults: restarted run $attempt stopped by a host pause ($reason); again"
    continue
  fi
  break
done
[[ $rc -eq 0 ]] || die "the run against the restarted simulator exited $rc: $(cat "$summary")"
check="$(python3 "$E2E_DIR/check_run_log.py" "$(json_field "$summary" run_folder)" \
  --method stochastic --completed --min-intercepted 1)" || die "the restarted run's log"
echo "e2e_faults: against the restarted simulator: $check"
echo "e2e_faults: passed"
