// Benchmark of a two-variable design study with three constraints on one soil and two slopes
// (the lunar wheel-sizing example).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "terramech/soil/soil_file.hpp"
#include "terramech/synthesis/sweep.hpp"
#include "terramech/synthesis/synthesis.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

namespace {

terramech::Study load_study(const std::string& name) {
  const std::filesystem::path source = TERRAMECH_SOURCE_DIR;
  return terramech::load_study_file(
      source / "examples" / "studies" / (name + ".yaml"),
      [&](const std::string& id) {
        const auto p = source / "vehicles" / (id + ".yaml");
        return std::make_pair(terramech::load_vehicle_file(p), p);
      },
      [&](const std::string& id) {
        return terramech::load_soil_file(source / "soils" / (id + ".yaml"));
      });
}

terramech::Study lunar_study() {
  return load_study("lunar-wheel-sizing");
}

void BM_LunarWheelSizingStudy(benchmark::State& state) {
  const auto study = lunar_study();
  for (auto _ : state) {
    auto r = terramech::solve_study(study, false);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_LunarWheelSizingStudy)->Unit(benchmark::kMillisecond);

void BM_LunarParetoFront20(benchmark::State& state) {
  const auto study = lunar_study();
  for (auto _ : state) {
    auto front = terramech::pareto_front(study, {"energy_per_metre", true}, 20);
    benchmark::DoNotOptimize(front);
  }
}
BENCHMARK(BM_LunarParetoFront20)->Unit(benchmark::kMillisecond);

// Forward sweeps, counted in vehicle evaluations (designs x soils x slopes) per second of
// wall-clock time.
void run_sweep(benchmark::State& state, const terramech::Study& study,
               const std::vector<terramech::SweepAxis>& axes, int threads) {
  terramech::SweepOptions options;
  options.threads = threads;
  std::size_t evaluations = 0;
  for (auto _ : state) {
    const auto r = terramech::sweep_study(study, axes, options);
    evaluations += r.evaluations;
    benchmark::DoNotOptimize(r.feasible);
  }
  state.counters["evaluations_per_second"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsRate);
}

// The lunar study without its torque requirement (which needs the operating point) is all
// closed form: 1000 x 1000 designs on two slopes, on one thread and on two. The loader adds
// `operating_margin >= 0` to a study that reads an operating-point figure (study.cpp); without
// the torque it reads none, so that constraint goes too.
void BM_ForwardSweepLunar(benchmark::State& state) {
  auto study = lunar_study();
  std::erase_if(study.constraints, [](const auto& c) {
    return c.metric == "torque_per_driven_wheel" || c.metric == "operating_margin";
  });
  run_sweep(state, study, {{"wheels.diameter", 0.3, 1.2, 1000}, {"wheels.width", 0.1, 0.5, 1000}},
            static_cast<int>(state.range(0)));
}
BENCHMARK(BM_ForwardSweepLunar)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

// The wheel-count trade (six-wheeled Curiosity template, 4 to 8 wheels) on MarsSim sand.
void BM_ForwardSweepWheelCount(benchmark::State& state) {
  run_sweep(state, load_study("wheel-count-trade"),
            {{"wheels.count", 4, 8, 5},
             {"wheels.diameter", 0.15, 1.0, 400},
             {"wheels.width", 0.05, 0.6, 400}},
            2);
}
BENCHMARK(BM_ForwardSweepWheelCount)->UseRealTime()->Unit(benchmark::kMillisecond);

// The README's sweep example: the whole lunar study, whose torque requirement needs the
// operating point on every design (issue 15's target: 3 million evaluations/s on two cores).
void BM_ForwardSweepLunarTorque(benchmark::State& state) {
  run_sweep(state, lunar_study(),
            {{"wheels.diameter", 0.3, 1.2, 1000}, {"wheels.width", 0.1, 0.5, 1000}}, 2);
}
BENCHMARK(BM_ForwardSweepLunarTorque)->UseRealTime()->Unit(benchmark::kMillisecond);

// The lunar study with Wong-Reece wheels (without the closed form's validity requirement),
// no sensitivities (issue 15's target: 2 s).
void BM_LunarWongReeceStudy(benchmark::State& state) {
  auto study = lunar_study();
  study.options.model = terramech::WheelModel::wong_reece;
  std::erase_if(study.constraints, [](const auto& c) { return c.metric == "sinkage_to_diameter"; });
  for (auto _ : state) {
    auto r = terramech::solve_study(study, false);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_LunarWongReeceStudy)->Unit(benchmark::kMillisecond);

}  // namespace
