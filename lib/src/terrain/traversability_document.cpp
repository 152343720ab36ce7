#include "terramech/terrain/traversability_document.hpp"

#include <algorithm>
#include <numbers>
#include <sstream>

#include "terramech/io/format.hpp"
#include "terramech/performance/evaluation_document.hpp"
#include "terramech/performance/vehicle_performance.hpp"

namespace terramech {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

std::string verdict_word(CellVerdict v) {
  switch (v) {
    case CellVerdict::go:
      return "go";
    case CellVerdict::too_steep:
      return "too_steep";
    case CellVerdict::rock:
      return "rock";
    case CellVerdict::soil:
      return "soil";
    case CellVerdict::nodata:
      return "nodata";
  }
  return "go";
}

}  // namespace

TraversabilityTotals traversability_totals(const TraversabilityMap& map) {
  TraversabilityTotals t;
  t.go = map.count(CellVerdict::go);
  double cost_sum = 0.0;
  for (std::size_t i = 0; i < map.verdicts.size(); ++i) {
    if (map.verdicts[i] != CellVerdict::go) continue;
    cost_sum += map.energy_per_metre[i];
    t.max_energy_per_metre = std::max(t.max_energy_per_metre, map.energy_per_metre[i]);
  }
  t.mean_energy_per_metre = t.go > 0 ? cost_sum / static_cast<double>(t.go) : 0.0;
  t.traversable_fraction = static_cast<double>(t.go) / static_cast<double>(map.verdicts.size());
  return t;
}

json::Value traversability_json(const TraversabilityMap& map, const Vehicle& vehicle,
                                const TraversabilityOptions& options, const std::string& dem,
                                const json::Value& map_file) {
  const TraversabilityTotals totals = traversability_totals(map);
  json::Array soil_rows;
  for (const SoilLimits& l : map.soils) {
    soil_rows.push_back(
        json::Object{{"soil", l.soil}, {"level_ok", l.level_ok}, {"max_slope", l.max_slope}});
  }
  json::Object counts;
  for (const CellVerdict v : {CellVerdict::go, CellVerdict::too_steep, CellVerdict::rock,
                              CellVerdict::soil, CellVerdict::nodata}) {
    counts.emplace_back(verdict_word(v), map.count(v));  // integers (docs/json.md)
  }
  return json::Object{{"dem", dem},
                      {"map", map_file},
                      {"vehicle", vehicle.id},
                      {"model", wheel_model_name(effective_model(vehicle, options.performance))},
                      {"evaluation", evaluation_json(vehicle, options.performance)},
                      {"baseline", map.baseline},
                      {"max_rock_height", map.max_rock_height ? json::Value(*map.max_rock_height)
                                                              : json::Value(nullptr)},
                      {"rocks_too_tall", map.rocks_too_tall},
                      {"soils", std::move(soil_rows)},
                      {"cells", std::move(counts)},
                      {"traversable_fraction", totals.traversable_fraction},
                      {"mean_energy_per_metre", totals.mean_energy_per_metre},
                      {"max_energy_per_metre", totals.max_energy_per_metre}};
}

std::string traversability_text(const TraversabilityMap& map, const Vehicle& vehicle,
                                const TraversabilityOptions& options, const std::string& dem,
                                const std::string& map_file, bool rocks_listed) {
  const auto cells = static_cast<double>(map.verdicts.size());
  const TraversabilityTotals totals = traversability_totals(map);
  const std::size_t go = totals.go;
  const double cost_mean = totals.mean_energy_per_metre;
  const double cost_max = totals.max_energy_per_metre;
  std::ostringstream t;
  t << "terramech terrain traversability: " << vehicle.id << " on " << dem << " -> " << map_file
    << "\n"
    << "  slopes over " << format_number(map.baseline) << " m ("
    << wheel_model_name(effective_model(vehicle, options.performance)) << " model)\n";
  for (const SoilLimits& l : map.soils) {
    t << "  " << l.soil << ": "
      << (l.level_ok ? "maximum slope " + format_number(l.max_slope * kDeg, 3) + " deg"
                     : std::string("cannot move on level ground"))
      << "\n";
  }
  if (map.max_rock_height) {
    t << "  negotiable rock height " << format_number(*map.max_rock_height) << " m";
    if (rocks_listed) t << "; " << map.rocks_too_tall << " listed rocks are taller";
    t << "\n";
  }
  t << "  go " << format_number(100.0 * static_cast<double>(go) / cells, 3)
    << " % of the cells; too steep " << map.count(CellVerdict::too_steep) << ", rocks "
    << map.count(CellVerdict::rock) << ", soil " << map.count(CellVerdict::soil);
  if (const std::size_t holes = map.count(CellVerdict::nodata); holes > 0)
    t << ", nodata " << holes;
  t << " cells\n";
  if (go > 0) {
    t << "  energy per metre over the go cells: mean " << format_number(cost_mean) << " J/m, max "
      << format_number(cost_max) << " J/m\n";
  }
  return t.str();
}

}  // namespace terramech
