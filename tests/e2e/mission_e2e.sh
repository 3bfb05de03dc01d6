#!/bin/bash
# (a) The real fidseek binary against fidseek-sim serve --world --scenario short over
# pseudo-terminals: the short mission completes with both methods at 3 cm/s, intercepts at
# least one fiducial, exits 0 and leaves a valid run log (check_run_log.py). Each method gets a
# fresh simulator, so each run starts from the scenario's start pose.
#
# Parameters (environment, both optional):
#   METHODS="stochastic spiral"  the methods to run, in order
#   DYNAMIXEL_PROTOCOL=1|2       the arm's servos speak this protocol: serve gets
#                                --dynamixel-protocol N and fidseek a copy of $CONFIG with
#                                [cyton] protocol = N (e2e_mission_protocol2 runs 2)
source "$(dirname "$0")/e2e_lib.sh"
source "$(dirname "$0")/headless_run_lib.sh"
e2e_setup "e2e-mission${DYNAMIXEL_PROTOCOL:+-p$DYNAMIXEL_PROTOCOL}"

SERVE_ARGS=()
if [[ -n "${DYNAMIXEL_PROTOCOL:-}" ]]; then
  SERVE_ARGS=(--dynamixel-protocol "$DYNAMIXEL_PROTOCOL")
  awk -v p="$DYNAMIXEL_PROTOCOL" '{ print } /^\[cyton\]$/ { print "protocol = " p }' "$CONFIG" \
    >"$WORK/fidseek.toml"
  grep -q "^protocol = $DYNAMIXEL_PROTOCOL\$" "$WORK/fidseek.toml" || die "no [cyton] in $CONFIG"
  CONFIG="$WORK/fidseek.toml"
fi

for method in ${METHODS:-stochastic spiral}; do
  headless_run "e2e_mission: $method" "$WORK/$method" "$method" "${SERVE_ARGS[@]}"
  run="$RUN"
  [[ $RUN_RC -eq 0 ]] || die "$method: fidseek exited $RUN_RC: $(cat "$run.summary.json")"
  [[ "$(json_field "$run.summary.json" completed)" == True ]] || die "$method: not completed"
  [[ "$(json_field "$run.summary.json" method)" == "$method" ]] || die "$method: summary method"
  folder="$(json_field "$run.summary.json" run_folder)"
  [[ -d "$folder" && "$folder" == "$run/logs/"* ]] || die "$method: run folder '$folder'"
  cmp -s <(python3 -c "import json,sys; print(json.dumps(json.load(open(sys.argv[1])), sort_keys=True))" "$run.summary.json") \
    <(python3 -c "import json,sys; print(json.dumps(json.load(open(sys.argv[1])), sort_keys=True))" "$folder/summary.json") ||
    die "$method: the summary on stdout differs from the run folder's"
  check="$(python3 "$E2E_DIR/check_run_log.py" "$folder" --method "$method" --completed \
    --min-intercepted 1)" || die "$method: run log check failed"
  fired="$(grep -o 'edge=rising fiducial=[0-9]*' "$run.serve.err" | sort -u | wc -l)"
  duration="$(json_field "$run.summary.json" duration_s)"
  if [[ -n "${DYNAMIXEL_PROTOCOL:-}" && "$DYNAMIXEL_PROTOCOL" == 2 ]]; then
    # The servos the firmware found are named in summary.json: MX(2.0) numbers, not 1.0 ones.
    grep -q 'MX-28(2.0)' "$run.summary.json" || die "$method: summary names no MX(2.0) servo"
  fi
  echo "e2e_mission: $method completed in ${duration} s after $RUN_ATTEMPT attempt(s): $check;" \
    "the world's sensor fired on $fired distinct fiducial(s)" \
    "(dynamixel protocol ${DYNAMIXEL_PROTOCOL:-of the config})"
done
echo "e2e_mission: passed"
