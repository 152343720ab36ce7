#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz build for a bounded time and fails on any finding (a
# crash, a sanitizer report, an exception other than InputError, a timeout or running out of
# memory). Seed corpora are the shipped files; what the fuzzer finds is kept under
# BUILD_DIR/corpus between runs, and a crashing input is written to BUILD_DIR/findings/.
# Usage: scripts/run-fuzz.sh [BUILD_DIR (default build/fuzz)] [TOTAL_SECONDS (default 60)]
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
  [fuzz_gdal_rasters]="fuzz/seeds/gdal"
  [fuzz_waypoints]="fuzz/seeds/waypoints"
)
targets=(fuzz_quantity fuzz_soil fuzz_vehicle fuzz_study fuzz_csv fuzz_wheel_tests fuzz_pgm_sidecar fuzz_terrain_inputs
  fuzz_gdal_rasters fuzz_waypoints)
each=$((total / ${#targets[@]}))
[ "$each" -ge 1 ] || each=1
mkdir -p "$build/findings"
status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  mkdir -p "$corpus"
  echo "fuzz: $t for ${each} s"
  # shellcheck disable=SC2086 # the seed directories are a list
  if ! "$build/fuzz/$t" "$corpus" ${seeds[$t]} -max_total_time="$each" -timeout=10 \
    -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/findings/$t-" \
    >"$build/$t.log" 2>&1; then
    echo "fuzz: $t found a problem; see $build/$t.log and $build/findings/" >&2
    tail -n 40 "$build/$t.log" >&2
    status=1
  fi
done
exit "$status"
