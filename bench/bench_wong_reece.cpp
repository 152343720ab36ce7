// Benchmarks of the Wong-Reece wheel: one operating point (root solve for theta_1, then drawbar
// pull and torque) and a 101-point slip curve.
#include <benchmark/benchmark.h>

#include <numbers>

#include "terramech/models/wong_reece.hpp"

namespace {

terramech::WongReeceSoil sand() {
  terramech::Soil s;
  s.density = 1600.0;
  s.bekker = {1.1, 990.0, 1528430.0, {}};
  s.shear = {1040.0, 28.0 * std::numbers::pi / 180.0, 0.01};
  return terramech::make_wong_reece_soil(s, terramech::gravity::earth);
}

void BM_WongReecePoint(benchmark::State& state) {
  const auto soil = sand();
  double slip = 0.0;
  double evaluations = 0.0;
  for (auto _ : state) {
    auto r = terramech::evaluate_wong_reece_wheel(soil, 0.5, 0.2, {}, 1000.0, slip);
    benchmark::DoNotOptimize(r);
    evaluations += r.iterations;
    slip = slip < 0.9 ? slip + 0.01 : 0.0;
  }
  // The stress integrals evaluated per point (the entry-angle solve's and the final one).
  state.counters["integrals"] = benchmark::Counter(evaluations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_WongReecePoint);

void BM_WongReeceCurve101(benchmark::State& state) {
  const auto soil = sand();
  for (auto _ : state) {
    double sum = 0.0;
    for (int k = 0; k <= 100; ++k) {
      sum += terramech::evaluate_wong_reece_wheel(soil, 0.5, 0.2, {}, 1000.0, 0.01 * k)
                 .forces.drawbar_pull;
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_WongReeceCurve101)->Unit(benchmark::kMicrosecond);

}  // namespace
