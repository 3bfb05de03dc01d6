#!/bin/bash
# Records tests/data/sil_short_stochastic again: fidseek (headless, stochastic, 3 cm/s, the
# e2e tests' short.fidseek.toml) against fidseek-sim serve --world --scenario short, as
# tests/e2e/mission_e2e.sh flies it, until one run completes (at most ATTEMPTS, default 5; a
# run that ends in a device fault or a host stall is not a recording of the mission). The run
# folder's events.log (run log v2), config.toml (the firmware's copy) and summary.json replace
# the committed ones.
# Usage: tests/data/record_sil_run.sh [BUILD_DIR]   (default build/host-release)
set -u
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$root/build/host-release}"
export FIDSEEK="$build/firmware/fidseek" FIDSEEK_SIM="$build/simulation/cli/fidseek-sim"
export SCENARIO="$root/simulation/scenarios/short.toml" CONFIG="$root/tests/e2e/short.fidseek.toml"
[[ -x "$FIDSEEK" && -x "$FIDSEEK_SIM" ]] || { echo "record_sil_run: build fidseek and fidseek-sim in $build first" >&2; exit 2; }
source "$root/tests/e2e/e2e_lib.sh"
source "$root/tests/e2e/headless_run_lib.sh"
e2e_setup record-sil
target="$root/tests/data/sil_short_stochastic"
for attempt in $(seq 1 "${ATTEMPTS:-5}"); do
  headless_run record_sil_run "$WORK/try-$attempt" stochastic
  if [[ $RUN_RC -eq 0 && "$(json_field "$RUN.summary.json" completed)" == True ]]; then
    folder="$(json_field "$RUN.summary.json" run_folder)"
    python3 "$root/tests/e2e/check_run_log.py" "$folder" --method stochastic --completed \
      --min-intercepted 1 || die "the completed run's log does not check"
    mkdir -p "$target"
    cp "$folder/events.log" "$folder/config.toml" "$folder/summary.json" "$target/"
    echo "record_sil_run: recorded $folder (attempt $attempt) into $target"
    exit 0
  fi
  echo "record_sil_run: attempt $attempt did not complete: $(cat "$RUN.summary.json")"
done
die "no completed run in ${ATTEMPTS:-5} attempts"
