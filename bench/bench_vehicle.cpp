// Benchmarks of the vehicle evaluation: one six-wheel rover on one soil and slope, with the
// operating point solved, and the maximum-slope search.
#include <benchmark/benchmark.h>

#include <numbers>

#include "terramech/performance/vehicle_performance.hpp"

namespace {

terramech::Vehicle six_wheel_rover() {
  terramech::Vehicle v;
  v.gravity = terramech::gravity::mars;
  v.mass = 899.0;
  v.locomotion = terramech::Locomotion::wheeled;
  v.wheels = terramech::WheelSet{6, 0.5, 0.4, 6, {24, 0.0075}, 3, {}};
  v.geometry.wheelbase = 2.2;
  v.geometry.cg_height = 1.0;
  return v;
}

terramech::Soil lunar_like() {
  terramech::Soil s;
  s.density = 1520.0;
  s.bekker = {1.0, 1400.0, 820000.0, {}};
  s.shear = {170.0, 35.0 * std::numbers::pi / 180.0, 0.018};
  return s;
}

void BM_VehicleOperatingPoint(benchmark::State& state) {
  const auto vehicle = six_wheel_rover();
  const auto soil = terramech::make_soil_model(lunar_like(), vehicle.gravity);
  terramech::PerformanceOptions o;
  o.model = static_cast<terramech::WheelModel>(state.range(0));
  double slope_deg = 0.0;
  for (auto _ : state) {
    o.slope = slope_deg * std::numbers::pi / 180.0;
    auto p = terramech::evaluate_vehicle(vehicle, soil, o);
    benchmark::DoNotOptimize(p);
    slope_deg = slope_deg < 10.0 ? slope_deg + 0.01 : 0.0;
  }
}
// Argument 0: closed-form Bekker wheels; 1: Wong-Reece wheels.
BENCHMARK(BM_VehicleOperatingPoint)->Arg(0)->Arg(1);

void BM_MaxClimbableSlope(benchmark::State& state) {
  const auto vehicle = six_wheel_rover();
  const auto soil = terramech::make_soil_model(lunar_like(), vehicle.gravity);
  terramech::PerformanceOptions o;
  o.model = static_cast<terramech::WheelModel>(state.range(0));
  for (auto _ : state) {
    auto m = terramech::max_climbable_slope(vehicle, soil, o);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_MaxClimbableSlope)->Arg(0)->Arg(1);

}  // namespace

#include "terramech/rocks/mean_free_path.hpp"

namespace {

void BM_MeanFreePathAreaLaw(benchmark::State& state) {
  const auto rocks = terramech::golombek_law(0.16);
  double d0 = 0.2;
  for (auto _ : state) {
    auto m = terramech::mean_free_path(rocks, terramech::MfpMode::physical, 4.0, d0);
    benchmark::DoNotOptimize(m);
    d0 = d0 < 0.6 ? d0 + 1e-4 : 0.2;
  }
}
BENCHMARK(BM_MeanFreePathAreaLaw);

void BM_MonteCarloMillionRocks(benchmark::State& state) {
  const auto rocks = terramech::viking_number_law(2);
  for (auto _ : state) {
    auto m = terramech::monte_carlo_mean_free_path(rocks, 4.0, 0.4, 1'000'000, 7);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_MonteCarloMillionRocks)->Unit(benchmark::kMillisecond);

}  // namespace

#include "terramech/report/report.hpp"

namespace {

// `report --uncertainty 1000` for one vehicle, soil and slope with the closed-form wheels
// (issue 12 target: <= 50 ms on two cores), all cores, wall-clock time.
void BM_ReportUncertainty1000(benchmark::State& state) {
  terramech::ReportRequest r;
  r.vehicle = six_wheel_rover();
  r.vehicle.id = "rover";
  terramech::Soil soil = lunar_like();
  soil.id = "lunar";
  soil.uncertainty["shear.friction_angle"] = {5.0 * std::numbers::pi / 180.0, false};
  soil.uncertainty["density"] = {40.0, false};
  soil.uncertainty["shear.shear_deformation_modulus"] = {0.005, true};
  r.soils = {soil};
  r.slopes = {10.0 * std::numbers::pi / 180.0};
  r.options.model = terramech::WheelModel::bekker;
  r.uncertainty = terramech::UncertaintyRequest{};
  r.uncertainty->samples = 1000;
  for (auto _ : state) {
    auto report = terramech::build_report(r);
    benchmark::DoNotOptimize(report);
  }
}
BENCHMARK(BM_ReportUncertainty1000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
