#!/usr/bin/env bash
# The control loop's jitter under CPU load, with and without real-time settings: the SIL
# mission (fidseek-sim serve --world + fidseek --headless --run, as tests/e2e does) with
# stress-ng's CPU workers on every core beside it, RUNS times per mode. Prints each run's
# outcome and jitter p50 / p99 / max (the summary's loop figures: |period - 10 ms|), then per
# mode the median p50, the worst p99, the worst max and the device faults.
#
#   toolchain/rt-bench.sh [RUNS]     (default 3; environment: STRESS_WORKERS (default: one per
#                                     CPU), STRESS_NICE (0), SIM_RT (1))
#
# Modes: "off" = [realtime] enabled = false (normal priority, pageable memory); "on" = enabled
# (SCHED_FIFO 80, mlockall). The simulator stands in for the robot's hardware, which no CPU load
# on the onboard computer slows down: it runs at SCHED_FIFO 70 in both modes (SIM_RT=0: normal
# priority), so the modes differ only in the firmware's settings. Needs the right to use
# SCHED_FIFO (root or RLIMIT_RTPRIO); without it the "on" mode warns and measures "off".
# Target (issue 10): p99 <= 1 ms and no device fault with real time on.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
runs="${1:-3}"
workers="${STRESS_WORKERS:-$(nproc)}"
sim_rt="${SIM_RT:-1}"
stress_nice="${STRESS_NICE:-0}"

command -v stress-ng >/dev/null || toolchain/install-deps.sh host
build="$root/build/host-release"
if [[ ! -x "$build/firmware/fidseek" || ! -x "$build/simulation/cli/fidseek-sim" ]]; then
  cmake --preset host-release >/dev/null
  nice -n 10 cmake --build --preset host-release -j2 --target fidseek fidseek-sim
fi
fidseek="$build/firmware/fidseek"
sim="$build/simulation/cli/fidseek-sim"
work="$(mktemp -d /tmp/fidseek-rt-bench.XXXXXX)"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  sleep 0.5
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

# The e2e configuration with [realtime] enabled set per mode.
for mode in off on; do
  value=false
  [[ $mode == on ]] && value=true
  sed -E "/^\[realtime\]/,/^\[/ s/^enabled = .*/enabled = $value/" \
    "$root/tests/e2e/short.fidseek.toml" >"$work/$mode.toml"
  grep -q "^enabled = $value" "$work/$mode.toml" || { echo "rt-bench: no [realtime] in the config" >&2; exit 1; }
done

sim_prefix=()
[[ $sim_rt == 1 ]] && sim_prefix=(chrt -f 70)

echo "rt-bench: $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg), stress-ng --cpu $workers," \
  "at nice $stress_nice, simulator ${sim_prefix[*]:-at normal priority}, $runs run(s) per mode"
nice -n "$stress_nice" stress-ng --cpu "$workers" --timeout 0 --quiet >/dev/null 2>&1 &
stress_pid=$!
pids+=("$stress_pid")
sleep 1

# The floor no setting inside the machine can beat: a SCHED_FIFO 99 thread (where allowed)
# sleeping 1 ms for 5 s under the same load; its longest gap is what the hypervisor (or anything
# above the kernel's scheduler) takes away. On a shared VM with a CPU quota: tens to hundreds of
# ms.
probe=()
chrt -f 99 true 2>/dev/null && probe=(chrt -f 99)
"${probe[@]}" python3 -c '
import time
gaps, last, end = [], time.monotonic(), time.monotonic() + 5
while last < end:
    time.sleep(0.001)
    now = time.monotonic(); gaps.append(now - last); last = now
gaps.sort()
print(f"rt-bench: probe, 1 ms sleeps for 5 s: gap p50 {1e3 * gaps[len(gaps) // 2]:.3f} ms, "
      f"p99 {1e3 * gaps[int(len(gaps) * 0.99)]:.3f} ms, max {1e3 * gaps[-1]:.3f} ms")'

results="$work/results.txt"
: >"$results"
for mode in off on; do
  for run in $(seq 1 "$runs"); do
    dir="$work/$mode-$run"
    mkdir -p "$dir"
    "${sim_prefix[@]}" "$sim" serve --world --scenario "$root/simulation/scenarios/short.toml" \
      --link-dir "$dir" >"$dir/serve.out" 2>"$dir/serve.err" &
    serve_pid=$!
    pids+=("$serve_pid")
    for _ in $(seq 1 100); do
      [[ -S "$dir/sensor.sock" ]] && grep -q '"pioneer"' "$dir/serve.out" && break
      sleep 0.1
    done
    set +e
    timeout 120 "$fidseek" --headless --run --config "$work/$mode.toml" \
      --pioneer-port "$dir/pioneer" --cyton-port "$dir/cyton" --sensor-socket "$dir/sensor.sock" \
      --log-dir "$dir/logs" --speed 3 >"$dir/summary.json" 2>"$dir/fidseek.err"
    set -e
    kill -TERM "$serve_pid" 2>/dev/null || true
    wait "$serve_pid" 2>/dev/null || true
    python3 - "$mode" "$run" "$dir/summary.json" >>"$results" <<'EOF'
import json, sys
mode, run, path = sys.argv[1:4]
try:
    s = json.load(open(path))
except (OSError, ValueError):
    print(f"{mode} {run} no-summary nan nan nan - - nan nan -1"); sys.exit()
loop = s.get("loop", {})
ms = lambda k: 1e3 * loop[k] if loop.get(k) is not None else float("nan")
reason = (s.get("reason") or "-").replace(" ", "_")[:70]
print(f"{mode} {run} {s['outcome']} {ms('jitter_p50_s'):.3f} {ms('jitter_p99_s'):.3f} "
      f"{ms('jitter_max_s'):.3f} {loop.get('scheduling', '-').replace(' ', '_')} {reason} "
      f"{ms('latency_max_s'):.3f} {ms('work_max_s'):.3f} {loop.get('overruns', -1)}")
EOF
    tail -n 1 "$results" | awk '{ printf "rt-bench: %-3s run %s: %-12s jitter p50 %7s  p99 %8s  max %8s ms; wake-up latency max %8s, work max %8s ms, %s overruns; %s %s\n", $1, $2, $3, $4, $5, $6, $9, $10, $11, $7, $8 }'
    grep -h "warning" "$dir/fidseek.err" | sed 's/^/rt-bench:   /' || true
  done
done

echo "rt-bench: summary under stress-ng --cpu $workers (ms; p50 = median of the runs, p99 and max = worst run)"
python3 - "$results" <<'EOF'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1]) if line.strip()]
for mode in ("off", "on"):
    r = [x for x in rows if x[0] == mode]
    if not r:
        continue
    p50 = [float(x[3]) for x in r]; p99 = [float(x[4]) for x in r]; mx = [float(x[5]) for x in r]
    faults = sum(1 for x in r if x[2] == "device-fault")
    finished = sum(1 for x in r if x[2] == "finished")
    print(f"  realtime {mode:3}: p50 {statistics.median(p50):.3f}  p99 {max(p99):.3f}  "
          f"max {max(mx):.3f}  finished {finished}/{len(r)}  device faults {faults}")
on = [x for x in rows if x[0] == "on"]
ok = on and all(float(x[4]) <= 1.0 and x[2] != "device-fault" for x in on)
print(f"  target (realtime on: p99 <= 1 ms, no device fault): {'met' if ok else 'NOT met'}")
EOF
