// A route over a 2048 x 2048 DEM (issue 31: at most 2 s on one core, cost tables included):
// Curiosity on MarsSim sand (Bekker wheels) across a generated fBm site, corner to corner.

#include <benchmark/benchmark.h>

#include "terramech/route/cost_table.hpp"
#include "terramech/route/route.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/terrain/fbm.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

using namespace terramech;

namespace {

const std::string kSource = TERRAMECH_SOURCE_DIR;

HeightGrid site2048() {
  FbmOptions o;
  o.size_x = o.size_y = 2048 * 0.5;  // 1024 m at 50 cm
  o.resolution = 0.5;
  o.hurst = 0.8;
  o.rms = 4.0;
  o.seed = 7;
  return generate_fbm(o);
}

// Route corner to corner, minimising `cost` (state.range(0): RouteCost).
void BM_Route2048(benchmark::State& state) {
  const auto cost = static_cast<RouteCost>(state.range(0));
  const HeightGrid dem = site2048();
  const Vehicle v = load_vehicle_file(kSource + "/vehicles/curiosity.yaml");
  const Soil sand = load_soil_file(kSource + "/soils/marssim-sand.yaml");
  const SoilMap map{dem.geometry, std::vector<std::uint16_t>(dem.geometry.cells(), 0), {sand.id}};
  const GridGeometry& g = dem.geometry;
  const std::vector<std::array<double, 2>> points{{g.x(8), g.y(g.rows - 9)},
                                                  {g.x(g.columns - 9), g.y(8)}};
  CostTableOptions o;
  o.performance.model = WheelModel::bekker;
  std::size_t expanded = 0;
  for (auto _ : state) {
    const RouteMap routes = route_map(dem, map, {cost_table(v, sand, o)}, {}, 0.3, 1.35);
    const RouteResult r = plan_route(dem, routes, points, {cost, 16, std::nullopt});
    expanded = r.expanded;
    benchmark::DoNotOptimize(r.energy);
  }
  state.counters["expanded"] = static_cast<double>(expanded);
}
BENCHMARK(BM_Route2048)
    ->ArgName("cost")
    ->Arg(static_cast<int>(RouteCost::energy))
    ->Arg(static_cast<int>(RouteCost::distance))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
