// Test data as a wheel model (issue 12 target): one test-data wheel point <= 100 ns. The file is
// examples/test-data/curiosity-wheel-generated.csv (5 loads, 21 slips, drawbar pull, torque and
// sinkage); the point lies between tested loads and slips, so each quantity interpolates across
// four load curves.

#include <benchmark/benchmark.h>

#include "terramech/models/test_data_wheel.hpp"

using namespace terramech;

namespace {

void BM_TestDataWheelPoint(benchmark::State& state) {
  const auto wheel = load_test_data_wheel(std::string(TERRAMECH_SOURCE_DIR) +
                                          "/examples/test-data/curiosity-wheel-generated.csv");
  double load = 520.0, slip = 0.237;
  for (auto _ : state) {
    const TestDataPoint p = evaluate_test_data_wheel(*wheel, load, slip);
    benchmark::DoNotOptimize(p.drawbar_pull);
    benchmark::DoNotOptimize(p.torque);
    benchmark::DoNotOptimize(p.sinkage);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TestDataWheelPoint);

// The drawbar pull alone, as the operating point's inversion to slip asks for it.
void BM_TestDataDrawbarPull(benchmark::State& state) {
  const auto wheel = load_test_data_wheel(std::string(TERRAMECH_SOURCE_DIR) +
                                          "/examples/test-data/curiosity-wheel-generated.csv");
  double load = 520.0, slip = 0.237;
  for (auto _ : state) {
    const WheelTableValue v = wheel->table.at(WheelQuantity::drawbar_pull, load, slip);
    benchmark::DoNotOptimize(v.value);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TestDataDrawbarPull);

}  // namespace
