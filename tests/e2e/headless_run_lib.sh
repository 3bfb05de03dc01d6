# Shared by the end-to-end scripts that fly one headless mission against a fresh simulator
# (source it after e2e_lib.sh):
#   headless_run LABEL PREFIX METHOD [serve args]
#       up to three attempts, attempt k in the folder PREFIX-k: serve --world started there
#       (serve args as given, "{run}" standing for that folder), fidseek --headless --run
#       --method METHOD --speed 3 against it, logs in PREFIX-k/logs, stdout (the summary) in
#       PREFIX-k.summary.json, stderr in PREFIX-k.fidseek.err. Only a run that failed because
#       the host paused the processes (host_stall) is tried again, each retry printed as
#       "LABEL: attempt k stopped by a host pause (...); again"; three in a row fail the caller's
#       later checks. Sets RUN (the last attempt's folder), RUN_ATTEMPT (its number) and RUN_RC
#       (fidseek's exit code).
: "${FIDSEEK:?}" "${CONFIG:?}"

headless_run() {
  local label="$1" prefix="$2" method="$3" reason arg
  shift 3
  local serve_args
  RUN_RC=1
  for RUN_ATTEMPT in 1 2 3; do
    RUN="$prefix-$RUN_ATTEMPT"
    serve_args=()
    for arg in "$@"; do
      serve_args+=("${arg//\{run\}/$RUN}")
    done
    start_serve "$RUN" "${serve_args[@]}"
    timeout 120 "$FIDSEEK" --headless --run --config "$CONFIG" --pioneer-port "$RUN/pioneer" \
      --cyton-port "$RUN/cyton" --sensor-socket "$RUN/sensor.sock" --log-dir "$RUN/logs" \
      --method "$method" --speed 3 >"$RUN.summary.json" 2>"$RUN.fidseek.err"
    RUN_RC=$?
    stop_serve
    reason="$(json_field "$RUN.summary.json" reason 2>/dev/null) $(json_field "$RUN.summary.json" outcome 2>/dev/null)"
    if [[ $RUN_RC -ne 0 ]] && host_stall "$reason"; then
      echo "$label: attempt $RUN_ATTEMPT stopped by a host pause ($reason); again"
      continue
    fi
    break
  done
}
