# libFuzzer targets (TERRAMECH_FUZZ=ON, clang only; the `fuzz` preset). scripts/run-fuzz.sh runs
# them for a bounded time on seed corpora made of the shipped files.
set(TERRAMECH_FUZZ_TARGETS fuzz_quantity fuzz_soil fuzz_vehicle fuzz_study fuzz_csv
  fuzz_wheel_tests fuzz_pgm_sidecar fuzz_terrain_inputs fuzz_soil_journal
  fuzz_test_data_wheel fuzz_option_specs fuzz_gdal_rasters fuzz_waypoints)
foreach(name IN LISTS TERRAMECH_FUZZ_TARGETS)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE terramech::terramech terramech_warnings)
  # The loaders' internal headers (yaml_edit.hpp) are fuzzed too.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
  target_compile_definitions(${name} PRIVATE TERRAMECH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
