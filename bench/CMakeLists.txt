add_executable(terramech_bench bench_wheel.cpp bench_vehicle.cpp bench_wong_reece.cpp
  bench_synthesis.cpp bench_terrain.cpp bench_traverse.cpp bench_fit.cpp bench_test_data.cpp)
target_link_libraries(terramech_bench PRIVATE terramech::terramech benchmark::benchmark
  terramech_warnings)
target_compile_definitions(terramech_bench PRIVATE TERRAMECH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
