#include "terramech/terrain/traversability.hpp"

#include <algorithm>
#include <cmath>

#include "terramech/error.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/performance/terrainability.hpp"
#include "terramech/terrain/terrain_stats.hpp"

namespace terramech {
namespace {

SoilLimits limits_on(const Vehicle& vehicle, const Soil& soil, const TraversabilityOptions& o) {
  SoilLimits l;
  l.soil = soil.id;
  const SoilModel model = make_soil_model(soil, vehicle.gravity);
  PerformanceOptions p = o.performance;
  p.slope = 0.0;
  const MaxSlope max = max_climbable_slope(vehicle, model, p);
  l.level_ok = max.level_ok;
  l.max_slope = max.level_ok ? max.slope : 0.0;
  if (!l.level_ok) return l;
  const int n = std::max(2, o.cost_slopes);
  for (int k = 0; k < n; ++k) {
    // The last point just inside the maximum, where the operating point still exists.
    const double slope = l.max_slope * static_cast<double>(k) / (n - 1) * (1.0 - 1e-9);
    p.slope = slope;
    const VehiclePerformance perf = evaluate_vehicle(vehicle, model, p);
    if (!perf.operating_point.feasible) break;  // cannot happen below the maximum slope
    l.slopes.push_back(slope);
    l.energy_per_metre.push_back(perf.operating_point.energy_per_metre);
  }
  if (l.slopes.empty()) l.level_ok = false;
  return l;
}

}  // namespace

std::size_t TraversabilityMap::count(CellVerdict v) const {
  return static_cast<std::size_t>(std::count(verdicts.begin(), verdicts.end(), v));
}

double energy_at(const SoilLimits& l, double slope) {
  if (l.slopes.empty()) return 0.0;
  if (slope <= l.slopes.front()) return l.energy_per_metre.front();
  if (slope >= l.slopes.back()) return l.energy_per_metre.back();
  const auto it = std::upper_bound(l.slopes.begin(), l.slopes.end(), slope);
  const auto k = static_cast<std::size_t>(it - l.slopes.begin());
  const double t = (slope - l.slopes[k - 1]) / (l.slopes[k] - l.slopes[k - 1]);
  return l.energy_per_metre[k - 1] + t * (l.energy_per_metre[k] - l.energy_per_metre[k - 1]);
}

TraversabilityMap traversability_map(const HeightGrid& dem, const SoilMap& soil_map,
                                     const std::vector<Soil>& soils, const Vehicle& vehicle,
                                     const std::vector<Rock>& rocks,
                                     const TraversabilityOptions& o) {
  const GridGeometry& g = dem.geometry;
  check_soil_map(g, soil_map, soils.size());
  TraversabilityMap map;
  map.geometry = g;
  const VehicleGeometry& vg = vehicle.geometry;
  map.baseline = o.baseline > 0.0 ? o.baseline
                 : vg.wheelbase   ? *vg.wheelbase
                 : vg.length      ? *vg.length
                                  : default_slope_baseline(g);
  map.baseline = std::min(map.baseline, 0.5 * std::min(g.width(), g.height()));
  for (const Soil& s : soils)
    map.soils.push_back(limits_on(vehicle, s, o));

  const std::vector<float> slopes = slope_map(dem, map.baseline);
  map.verdicts.assign(g.cells(), CellVerdict::go);
  map.energy_per_metre.assign(g.cells(), 0.0);
  for (std::size_t i = 0; i < g.cells(); ++i) {
    const SoilLimits& l = map.soils[soil_map.cells[i]];
    const auto slope = static_cast<double>(slopes[i]);
    if (std::isnan(slope)) {
      map.verdicts[i] = CellVerdict::nodata;  // slope_map: a hole in the cell's stencil
    } else if (!l.level_ok) {
      map.verdicts[i] = CellVerdict::soil;
    } else if (slope > l.max_slope) {
      map.verdicts[i] = CellVerdict::too_steep;
    } else {
      map.energy_per_metre[i] = energy_at(l, slope);
    }
  }
  map.max_rock_height = max_negotiable_rock_height(vehicle, o.friction);
  if (map.max_rock_height) {
    for (const Rock& k : rocks) {
      if (k.height <= *map.max_rock_height) continue;
      ++map.rocks_too_tall;
      for_each_cell_within(g, k.x, k.y, 0.5 * k.diameter,
                           [&](std::size_t c, std::size_t r, double, double) {
                             const std::size_t i = g.index(c, r);
                             if (map.verdicts[i] == CellVerdict::nodata) return;
                             map.verdicts[i] = CellVerdict::rock;
                             map.energy_per_metre[i] = 0.0;
                           });
    }
  }
  return map;
}

}  // namespace terramech
