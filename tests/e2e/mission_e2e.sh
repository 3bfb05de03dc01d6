#!/bin/bash
# (a) The real fidseek binary against fidseek-sim serve --world --scenario short over
# pseudo-terminals: the short mission completes with both methods at 3 cm/s, intercepts at
# least one fiducial, exits 0 and leaves a valid run log (check_run_log.py). Each method gets a
# fresh simulator, so each run starts from the scenario's start pose.
source "$(dirname "$0")/e2e_lib.sh"
source "$(dirname "$0")/headless_run_lib.sh"
e2e_setup e2e-mission

for method in stochastic spiral; do
  headless_run "e2e_mission: $method" "$WORK/$method" "$method"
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
  echo "e2e_mission: $method completed in ${duration} s after $RUN_ATTEMPT attempt(s): $check;" \
    "the world's sensor fired on $fired distinct fiducial(s)"
done
echo "e2e_mission: passed"
