// Benchmark of `terramech fit` (issue 12, target <= 2 s): a 3-parameter Wong-Reece fit
// (friction angle, shear deformation modulus, k_phi) to 20 tests (2 loads x 10 slips, drawbar
// pull, torque and sinkage each), with the default 8 starts, from a wrong start soil.
#include <benchmark/benchmark.h>

#include <numbers>
#include <random>

#include "terramech/validation/compare.hpp"
#include "terramech/validation/fit.hpp"

namespace {

// Ding et al. 2011 Table 2, the soil of soils/ding2011-simulant.yaml, in SI.
terramech::Soil simulant() {
  terramech::Soil s;
  s.id = "ding2011-simulant";
  s.density = 1605.0;
  s.bekker = {1.1, 15600.0, 2407400.0, {}};
  s.shear = {250.0, 31.9 * std::numbers::pi / 180.0, 0.011};
  return s;
}

terramech::WheelTests twenty_points() {
  using namespace terramech;
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  WheelTests t;
  t.origin = "synthetic";
  for (const double load : {80.0, 120.0}) {
    for (int k = 0; k < 10; ++k) {
      WheelTestPoint p;
      p.diameter = 0.3147;
      p.width = 0.165;
      p.load = load;
      p.slip = 0.1 * k;
      const auto w = predict_wheel(simulant(), WheelModel::wong_reece, BulldozingOnset::onset, p);
      p.drawbar_pull = w.drawbar_pull + g(rng);
      p.torque = w.torque + 0.2 * g(rng);
      p.sinkage = w.sinkage + 0.0005 * g(rng);
      t.points.push_back(p);
    }
  }
  return t;
}

void BM_FitWongReece3Params20Points(benchmark::State& state) {
  using namespace terramech;
  const WheelTests tests = twenty_points();
  Soil start = simulant();
  start.shear.friction_angle *= 0.75;
  start.shear.shear_deformation_modulus *= 3.0;
  start.bekker.k_phi *= 0.4;
  FitOptions o;
  o.model = WheelModel::wong_reece;
  o.keys = {"shear.friction_angle", "shear.shear_deformation_modulus", "bekker.k_phi"};
  o.errors = {1.0, 0.2, 0.0005};
  int evaluations = 0;
  for (auto _ : state) {
    const auto fit = fit_soil(start, tests, o);
    evaluations = fit.evaluations;
    benchmark::DoNotOptimize(fit);
  }
  state.counters["file_evaluations"] = evaluations;
}
BENCHMARK(BM_FitWongReece3Params20Points)->Unit(benchmark::kMillisecond);

}  // namespace
