#!/bin/bash
# Permanent start-up errors are reported at once with their true cause and their own exit code
# (firmware/device_paths.hpp, firmware/README.md "Exit status"): a device path that is
# /dev/null (a character device, not a tty), a regular file, a directory or missing -> exit 4
# naming the device and what the path is; a sensor socket path that is missing -> exit 4; a
# run-log folder that cannot be created -> exit 5, not 4. Each within 3 s of wall time (the
# retries' start-up timeout is 15 s). Usage: device_errors_test.sh FIDSEEK CONFIG
set -u
fidseek="$1"
config="$2"
work="$(mktemp -d /tmp/fidseek-device-errors.XXXXXX)"
trap 'rm -rf "$work"' EXIT
touch "$work/regular"
mkdir "$work/logs"
failures=0

# expect CODE FRAGMENT ARGS...: fidseek --headless --run with ARGS exits CODE within 3 s and
# its last stderr line contains FRAGMENT.
# FIDSEEK_TIME_SCALE (CMake sets it for the sanitizer build, whose -O0 ASan code builds the
# mission's reach ~20 times slower): the bounds below are the release build's, times it.
scale="${FIDSEEK_TIME_SCALE:-1}"
expect() {
  local code="$1" fragment="$2" start end ms rc last
  shift 2
  start=$(date +%s%N)
  timeout $((10 * scale)) "$fidseek" --headless --run --config "$config" "$@" >/dev/null 2>"$work/err"
  rc=$?
  end=$(date +%s%N)
  ms=$(((end - start) / 1000000))
  last="$(tail -n 1 "$work/err")"
  if [[ "$rc" != "$code" || "$last" != *"$fragment"* ]] || ((ms > 3000 * scale)); then
    echo "FAIL: $* -> exit $rc after $ms ms: $last (expected exit $code, \"$fragment\", < $((3 * scale)) s)"
    failures=$((failures + 1))
  else
    echo "ok exit $rc, $ms ms: $last"
  fi
}

sensor=(--sensor-socket "$work/no-such.sock" --log-dir "$work/logs")
expect 4 "base: /dev/null: a character device that is not a tty, not a serial port" \
  --pioneer-port /dev/null --cyton-port "$work/regular" "${sensor[@]}"
expect 4 "base: $work/regular: a regular file, not a serial port" \
  --pioneer-port "$work/regular" --cyton-port /dev/null "${sensor[@]}"
expect 4 "base: $work: a directory, not a serial port" \
  --pioneer-port "$work" --cyton-port /dev/null "${sensor[@]}"
expect 4 "base: $work/absent: No such file or directory" \
  --pioneer-port "$work/absent" --cyton-port /dev/null "${sensor[@]}"
expect 4 "arm: /dev/null: a character device that is not a tty, not a serial port" \
  --pioneer-port /dev/ptmx --cyton-port /dev/null "${sensor[@]}"
expect 5 "run log: cannot create $work/regular/runs" \
  --pioneer-port /dev/ptmx --cyton-port /dev/null --sensor-socket "$work/no-such.sock" \
  --log-dir "$work/regular/runs"
echo "device_errors: $failures failure(s)"
((failures == 0))
