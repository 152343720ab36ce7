#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz build for a bounded time and fails on any finding (a
# crash, a sanitizer report, an exception other than InputError, a timeout or running out of
# memory). Seed corpora are the shipped files; what the fuzzer finds is kept under
# BUILD_DIR/corpus between runs, and a crashing input is written to BUILD_DIR/findings/.
# Usage: scripts/run-fuzz.sh [BUILD_DIR (default build/fuzz)] [TOTAL_SECONDS (default 60)]
# Targets run two at a time; TOTAL_SECONDS is the wall time of the whole run.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/fuzz}
total=${2:-60}
declare -A seeds=(
  [fuzz_quantity]="fuzz/seeds/quantity"
  [fuzz_soil]="soils tests/bad-input"
  [fuzz_vehicle]="vehicles"
  [fuzz_study]="examples/studies"
  [fuzz_csv]="fuzz/seeds/csv"
  [fuzz_wheel_tests]="tests/data"
  [fuzz_pgm_sidecar]="fuzz/seeds/pgm"
  [fuzz_terrain_inputs]="fuzz/seeds/terrain"
  [fuzz_soil_journal]="fuzz/seeds/journal"
  [fuzz_test_data_wheel]="fuzz/seeds/test-data examples/test-data tests/data"
  [fuzz_option_specs]="fuzz/seeds/option-specs"
  [fuzz_gdal_rasters]="fuzz/seeds/gdal"
  [fuzz_waypoints]="fuzz/seeds/waypoints"
)
targets=(fuzz_quantity fuzz_soil fuzz_vehicle fuzz_study fuzz_csv fuzz_wheel_tests fuzz_pgm_sidecar fuzz_terrain_inputs
  fuzz_soil_journal fuzz_test_data_wheel fuzz_option_specs fuzz_gdal_rasters fuzz_waypoints)
# Dictionaries (libFuzzer -dict) of the targets that have one.
declare -A dicts=(
  [fuzz_soil_journal]="fuzz/journal.dict"
  [fuzz_option_specs]="fuzz/option_specs.dict"
)
# The budget is split evenly: two targets run at a time (the machine's two cores), each for
# 2 x TOTAL / (number of targets) seconds, so the whole run takes about TOTAL seconds.
each=$((2 * total / ${#targets[@]}))
[ "$each" -ge 1 ] || each=1
mkdir -p "$build/findings"
run_one() {
  local t=$1 corpus="$build/corpus/$1" dict=()
  mkdir -p "$corpus"
  [ -n "${dicts[$t]:-}" ] && dict=(-dict="${dicts[$t]}")
  # shellcheck disable=SC2086 # the seed directories are a list
  if ! "$build/fuzz/$t" "$corpus" ${seeds[$t]} "${dict[@]}" -max_total_time="$each" \
    -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$build/findings/$t-" >"$build/$t.log" 2>&1; then
    echo "fuzz: $t found a problem; see $build/$t.log and $build/findings/" >&2
    tail -n 40 "$build/$t.log" >&2
    return 1
  fi
}
status=0
for ((k = 0; k < ${#targets[@]}; k += 2)); do
  pids=()
  for t in "${targets[@]:k:2}"; do
    echo "fuzz: $t for ${each} s"
    run_one "$t" &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do
    wait "$pid" || status=1
  done
done
exit "$status"
