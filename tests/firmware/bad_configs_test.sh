#!/bin/bash
# Every file in bad_configs/ is a configuration fidseek must refuse: `fidseek --check-config FILE`
# exits 3 (configuration), names FILE:LINE:COLUMN: key '...', contains the fragment its second
# comment line states ("# EXPECT: ..."), and answers within 1 s (of CPU; 3 s of wall time). Then the paths that are not
# configuration files at all (a FIFO, /dev/zero, /dev/urandom, a directory, a file over 1 MiB)
# must be refused at once with what they are. Usage: bad_configs_test.sh FIDSEEK DIR
set -u
fidseek="$1"
dir="$2"
work="$(mktemp -d /tmp/fidseek-bad-configs.XXXXXX)"
trap 'rm -rf "$work"' EXIT
failures=0
checked=0

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# check PATH FRAGMENT NEEDS_LINE: runs --check-config, checks exit 3, the fragment, the time.
# "Answered within 1 s" is checked on the CPU time the check took (user + system), which a
# loaded host does not inflate; the wall time only has to stay under 3 s (a hang, a read of an
# endless file or a wait on a FIFO would hit that), and is printed.
# FIDSEEK_TIME_SCALE (CMake sets it for the sanitizer build, whose -O0 ASan code computes the
# arm's reach ~20 times slower): the bounds below are the release build's, times it.
scale="${FIDSEEK_TIME_SCALE:-1}"
check() {
  local path="$1" fragment="$2" needs_line="$3" start end ms code out cpu
  start=$(date +%s%N)
  out="$( { TIMEFORMAT='%U %S'; time timeout $((3 * scale)) "$fidseek" --check-config "$path" 2>&1; } 2>"$work/time")"
  code=$?
  end=$(date +%s%N)
  ms=$(((end - start) / 1000000))
  cpu=$(awk '{ printf "%d", ($1 + $2) * 1000 }' "$work/time")
  checked=$((checked + 1))
  if [[ "$code" != 3 ]]; then
    fail "$path: exit $code (expected 3): $out"
    return
  fi
  if ((cpu > 1000 * scale)); then
    fail "$path: took $cpu ms of CPU (limit $((1000 * scale)) ms)"
  fi
  if [[ "$out" != *"$fragment"* ]]; then
    fail "$path: message lacks \"$fragment\": $out"
  fi
  local rest="${out#"fidseek: $path:"}"
  if [[ "$needs_line" == 1 ]] && { [[ "$rest" == "$out" ]] || ! [[ "$rest" =~ ^[0-9]+:[0-9]+:\ key\ \'[a-z0-9_.]+\' ]]; }; then
    fail "$path: message does not start with FILE:LINE:COLUMN: key '...': $out"
  fi
  echo "ok ${cpu} ms CPU, ${ms} ms wall, $(basename "$path"): ${out#fidseek: }"
}

count=0
for file in "$dir"/*.toml; do
  count=$((count + 1))
  expect="$(sed -n '2s/^# EXPECT: //p' "$file")"
  [[ -n "$expect" ]] || { fail "$file has no '# EXPECT: ' second line"; continue; }
  check "$file" "$expect" 1
done
((count >= 40)) || fail "only $count bad configurations in $dir (at least 40)"

mkfifo "$work/fifo"
check "$work/fifo" "it is a FIFO (named pipe), not a regular file" 0
check /dev/zero "it is a character device, not a regular file" 0
check /dev/urandom "it is a character device, not a regular file" 0
mkdir "$work/folder"
check "$work/folder" "it is a directory, not a regular file" 0
head -c $((1024 * 1024 + 1)) /dev/zero | tr '\0' '#' >"$work/huge.toml"
check "$work/huge.toml" "1048577 bytes; a configuration file is at most 1048576 bytes" 0
check "$work/absent.toml" "No such file or directory" 0

echo "bad_configs: $checked refused, $failures failure(s)"
((failures == 0))
