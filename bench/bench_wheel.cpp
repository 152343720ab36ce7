// Benchmarks of the closed-form models. Run: build/release/bench/terramech_bench
//   --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <numbers>

#include "terramech/models/rigid_wheel.hpp"
#include "terramech/models/track.hpp"

namespace {

terramech::Soil dry_sand() {
  terramech::Soil s;
  s.density = 1600.0;
  s.bekker = {1.1, 990.0, 1528430.0, {}};
  s.shear = {1040.0, 28.0 * std::numbers::pi / 180.0, 0.01};
  return s;
}

// One closed-form wheel evaluation (sinkage, compaction, bulldozing, thrust at a slip, drawbar
// pull) on a soil whose constants were computed once, as an optimiser or a vehicle evaluation
// does. The load varies so that nothing is folded away.
void BM_BekkerWheel(benchmark::State& state) {
  const auto soil = terramech::make_soil_model(dry_sand(), terramech::gravity::earth);
  const terramech::RigidWheel wheel{0.5, 0.2, {24, 0.0075}};
  double load = 1000.0;
  for (auto _ : state) {
    const auto r = terramech::evaluate_bekker_wheel(soil, wheel, load, 0.2);
    benchmark::DoNotOptimize(r);
    load = load < 2000.0 ? load + 1.0 : 1000.0;
  }
}
BENCHMARK(BM_BekkerWheel);

// The same, with the soil constants (Terzaghi factors) computed for every evaluation.
void BM_BekkerWheelIncludingSoilConstants(benchmark::State& state) {
  const auto sand = dry_sand();
  const terramech::RigidWheel wheel{0.5, 0.2, {24, 0.0075}};
  double load = 1000.0;
  for (auto _ : state) {
    const auto soil = terramech::make_soil_model(sand, terramech::gravity::earth);
    const auto r = terramech::evaluate_bekker_wheel(soil, wheel, load, 0.2);
    benchmark::DoNotOptimize(r);
    load = load < 2000.0 ? load + 1.0 : 1000.0;
  }
}
BENCHMARK(BM_BekkerWheelIncludingSoilConstants);

void BM_Track(benchmark::State& state) {
  const auto soil = terramech::make_soil_model(dry_sand(), terramech::gravity::earth);
  const terramech::Track track{2.67, 0.38, {}};
  double load = 50e3;
  for (auto _ : state) {
    const auto r = terramech::evaluate_track(soil, track, load, 0.2);
    benchmark::DoNotOptimize(r);
    load = load < 60e3 ? load + 1.0 : 50e3;
  }
}
BENCHMARK(BM_Track);

}  // namespace

BENCHMARK_MAIN();
