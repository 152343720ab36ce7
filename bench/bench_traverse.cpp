// The quasi-static traverse (issue 14 targets): >= 10^4 x real time for a six-wheel rover at
// 5 cm/s on a 100 m x 100 m DEM at 5 cm with a 0.1 s step and closed-form wheels; >= 10^3 x
// with Wong-Reece wheels. The counter real_time_factor is simulated over wall time.

#include <benchmark/benchmark.h>

#include "terramech/soil/soil_file.hpp"
#include "terramech/terrain/fbm.hpp"
#include "terramech/traverse/drive.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

using namespace terramech;

namespace {

void drive(benchmark::State& state, WheelModel model, double distance) {
  const std::string src = TERRAMECH_SOURCE_DIR;
  const Vehicle v = load_vehicle_file(src + "/vehicles/curiosity.yaml");
  const Soil s = load_soil_file(src + "/soils/marssim-sand.yaml");
  FbmOptions f;
  f.size_x = f.size_y = 100.0;
  f.resolution = 0.05;
  f.hurst = 0.7;
  f.rms = 0.05;
  const HeightGrid dem = generate_fbm(f);
  SoilMap map;
  map.geometry = dem.geometry;
  map.cells.assign(dem.geometry.cells(), 0);
  map.soils = {s.id};
  DriveOptions o;
  o.start_x = 10.0;
  o.start_y = 50.0;
  o.distance = distance;
  o.performance.speed = 0.05;
  o.dt = 0.1;
  o.performance.model = model;
  double simulated = 0.0;
  for (auto _ : state) {
    const DriveResult r = simulate_drive(v, dem, map, {s}, o);
    simulated += r.duration;
    benchmark::DoNotOptimize(r.energy);
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

void BM_DriveBekker(benchmark::State& state) {
  drive(state, WheelModel::bekker, 10.0);  // 2000 steps
}
BENCHMARK(BM_DriveBekker)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DriveWongReece(benchmark::State& state) {
  drive(state, WheelModel::wong_reece, 10.0);  // 2000 steps, after the table is built
}
BENCHMARK(BM_DriveWongReece)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
