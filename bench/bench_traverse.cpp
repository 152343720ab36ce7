// The quasi-static traverse (issue 14 targets): >= 10^4 x real time for a six-wheel rover at
// 5 cm/s on a 100 m x 100 m DEM at 5 cm with a 0.1 s step and closed-form wheels; >= 10^3 x
// with Wong-Reece wheels. The counter real_time_factor is simulated over wall time.
//
// Then the traverse's JSON (issue "Speed": its steps written at >= 200 MB/s): the bytes of
// drive_json_text, and for comparison of json::dump(drive_json(...)) through the JSON tree, of
// a 20 m drive at 5 cm/s (4,000 steps), in bytes per second.

#include <benchmark/benchmark.h>

#include "terramech/io/json.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/terrain/fbm.hpp"
#include "terramech/traverse/drive.hpp"
#include "terramech/traverse/drive_page.hpp"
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

// The 20 m drive of the JSON benchmarks, simulated once.
struct JsonCase {
  Vehicle vehicle;
  DriveOptions options;
  SoilMap map;
  DriveResult result;
};

const JsonCase& json_case() {
  static const JsonCase c = [] {
    const std::string src = TERRAMECH_SOURCE_DIR;
    JsonCase j;
    j.vehicle = load_vehicle_file(src + "/vehicles/curiosity.yaml");
    const Soil s = load_soil_file(src + "/soils/marssim-sand.yaml");
    FbmOptions f;
    f.size_x = f.size_y = 30.0;
    f.resolution = 0.05;
    f.hurst = 0.7;
    f.rms = 0.01;
    const HeightGrid dem = generate_fbm(f);
    j.map.geometry = dem.geometry;
    j.map.cells.assign(dem.geometry.cells(), 0);
    j.map.soils = {s.id};
    j.options.start_x = 5.0;
    j.options.start_y = 15.0;
    j.options.distance = 20.0;
    j.options.performance.speed = 0.05;
    j.options.performance.model = WheelModel::bekker;
    j.result = simulate_drive(j.vehicle, dem, j.map, {s}, j.options);
    return j;
  }();
  return c;
}

void BM_DriveJsonText(benchmark::State& state) {
  const JsonCase& c = json_case();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = drive_json_text(c.result, c.vehicle, c.options, c.map);
    bytes += text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
  state.counters["steps"] = static_cast<double>(c.result.steps.size());
}
BENCHMARK(BM_DriveJsonText)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DriveJsonTree(benchmark::State& state) {
  const JsonCase& c = json_case();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = json::dump(drive_json(c.result, c.vehicle, c.options, c.map));
    bytes += text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_DriveJsonTree)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
