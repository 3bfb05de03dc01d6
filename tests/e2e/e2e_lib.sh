# Shared by the end-to-end scripts (source it). Needs FIDSEEK, FIDSEEK_SIM, SCENARIO, CONFIG.
#   e2e_setup NAME          a unique work folder in $WORK, cleanup of everything started on exit
#   start_serve DIR [args]  fidseek-sim serve --world --scenario $SCENARIO --link-dir DIR in the
#                           background; waits (bounded) for its JSON line; sets SERVE_PID
#   stop_serve              SIGTERM, bounded wait, SIGKILL if it hangs
#   host_stall REASON       true when a run ended because the host paused the processes
#   start_console_in_tmux DIR COLUMNS ROWS
#                           fidseek's console in tmux session "fidseek" on $TMUX_SOCKET against
#                           serve's devices in DIR, logs in $WORK/logs, stderr in
#                           $WORK/fidseek.err, exit code in $WORK/fidseek.exit; waits for IDLE
#   pane / keys ARGS...     the console's screen as text / keys typed into it (tmux session
#                           "fidseek" on $TMUX_SOCKET)
#   session_clock           the header's "session X s" on the screen now
#   header / detail         the console's header row / its two fault-detail rows as one line
#   run_folders             how many run folders $WORK/logs holds
#   last_arm / arm_parked L serve's last arm line (start_serve's DIR.serve.err) / true when the
#                           arm line L is at rest with every joint within 0.02 rad of 0
#   stuck_bound_1s          CONFIG becomes a copy with [sensor] stuck_after_s = 1 s (the robot's
#                           5 s would only make a test wait), everything else as it was
set -u

: "${FIDSEEK:?}" "${FIDSEEK_SIM:?}" "${SCENARIO:?}" "${CONFIG:?}"
E2E_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
STARTED_PIDS=()
SERVE_PID=""
SERVE_ERR=""

e2e_setup() {
  WORK="$(mktemp -d "/tmp/fidseek-$1.XXXXXX")"
  trap e2e_cleanup EXIT
  trap 'exit 130' INT TERM
}

e2e_cleanup() {
  local pid
  for pid in "${STARTED_PIDS[@]}"; do
    kill -TERM "$pid" 2>/dev/null
  done
  for pid in "${STARTED_PIDS[@]}"; do
    for _ in $(seq 1 30); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -KILL "$pid" 2>/dev/null
  done
  if [[ -n "${TMUX_SOCKET:-}" ]]; then
    tmux -S "$TMUX_SOCKET" kill-server 2>/dev/null
  fi
  if [[ "${KEEP_WORK:-0}" != 1 && -n "${WORK:-}" ]]; then
    rm -rf "$WORK"
  fi
}

die() {
  echo "FAIL: $*" >&2
  if [[ -n "${WORK:-}" ]]; then
    for f in "$WORK"/*.err "$WORK"/*.out; do
      [[ -f "$f" ]] && { echo "--- tail of $f" >&2; tail -n 15 "$f" >&2; }
    done
  fi
  exit 1
}

# Waits up to $2 seconds (0.1 s polls) for the command $1 to succeed.
wait_for() {
  local tries
  tries=$(awk -v s="$2" 'BEGIN { print int(s * 10) }')
  for _ in $(seq 1 "$tries"); do
    eval "$1" && return 0
    sleep 0.1
  done
  return 1
}

# The simulator stands in for the robot's hardware, which no load on the onboard computer slows
# down: where the system allows it, serve runs at SCHED_FIFO 70, below the firmware's loop (80,
# short.fidseek.toml [realtime]), so a loaded test host does not starve the emulated devices into
# reply timeouts the firmware did not cause. Elsewhere it runs at normal priority.
SERVE_PRIORITY=()
chrt -f 70 true 2>/dev/null && SERVE_PRIORITY=(chrt -f 70)

start_serve() {
  local dir="$1"
  shift
  mkdir -p "$dir"
  "${SERVE_PRIORITY[@]}" "$FIDSEEK_SIM" serve --world --scenario "$SCENARIO" --link-dir "$dir" "$@" \
    >"$dir.serve.out" 2>>"$dir.serve.err" &
  SERVE_PID=$!
  SERVE_ERR="$dir.serve.err"
  STARTED_PIDS+=("$SERVE_PID")
  wait_for "grep -q '\"pioneer\"' '$dir.serve.out'" 10 || die "serve did not print its ports"
  wait_for "[[ -S '$dir/sensor.sock' ]]" 5 || die "serve has no sensor socket"
}

stop_serve() {
  [[ -n "$SERVE_PID" ]] || return 0
  kill -TERM "$SERVE_PID" 2>/dev/null
  wait_for "! kill -0 $SERVE_PID 2>/dev/null" 5 || kill -KILL "$SERVE_PID" 2>/dev/null
  wait "$SERVE_PID" 2>/dev/null
  SERVE_PID=""
}

# The test host is a shared VM that pauses every process now and then for 100-350 ms; the
# firmware rightly stops on such a gap (its loop-stall bound, or the Pioneer client's host-stall
# guard; short.fidseek.toml raises both above the usual pauses). Only those outcomes are
# retried, each retry is printed, and three in a row fail the test.
host_stall() {
  [[ "$1" == *"loop-stalled"* || "$1" == *"control loop stalled"* ]]
}

# The summary's field $2 from JSON file $1.
json_field() {
  python3 -c "import json,sys; print(json.load(open(sys.argv[1])).get(sys.argv[2]))" "$1" "$2"
}

start_console_in_tmux() {
  local dir="$1" shown=""
  tmux -S "$TMUX_SOCKET" new-session -d -s fidseek -x "$2" -y "$3" \
    "LANG=C.UTF-8 '$FIDSEEK' --config '$CONFIG' --pioneer-port '$dir/pioneer' \
     --cyton-port '$dir/cyton' --sensor-socket '$dir/sensor.sock' --log-dir '$WORK/logs' \
     2>'$WORK/fidseek.err'; echo \$? >'$WORK/fidseek.exit'; sleep 600" ||
    die "tmux did not start"
  for _ in $(seq 1 200); do
    shown="$(tmux -S "$TMUX_SOCKET" capture-pane -p -t fidseek 2>/dev/null)"
    [[ "$shown" == *"sensor connected"* && "$shown" == *IDLE* ]] && return 0
    sleep 0.1
  done
  die "the console did not come up: $shown"
}

pane() { tmux -S "$TMUX_SOCKET" capture-pane -p -t fidseek; }
keys() { tmux -S "$TMUX_SOCKET" send-keys -t fidseek "$@"; }
session_clock() { pane | sed -n 's/.*session \([0-9.]*\) s.*/\1/p' | head -n 1; }
header() { pane | head -n 1; }
detail() { pane | sed -n '6,7p' | tr '\n' ' '; }
run_folders() { find "$WORK/logs" -mindepth 1 -maxdepth 1 -type d 2>/dev/null | wc -l; }

last_arm() { grep ' arm ' "$SERVE_ERR" | tail -n 1; }
arm_parked() {
  [[ "$1" == *"moving=no"* ]] || return 1
  sed -n 's/.*joints_rad=\([-0-9.,]*\).*/\1/p' <<<"$1" |
    awk -F, '{ for (i = 1; i <= 7; ++i) if ($i > 0.02 || $i < -0.02) exit 1; exit !(NF == 7) }'
}

stuck_bound_1s() {
  sed 's/^kind = "socket"$/kind = "socket"\nstuck_after_s = 1.0/' "$CONFIG" >"$WORK/stuck-1s.fidseek.toml"
  grep -q '^stuck_after_s = 1.0$' "$WORK/stuck-1s.fidseek.toml" || die "could not set stuck_after_s"
  CONFIG="$WORK/stuck-1s.fidseek.toml"
}
