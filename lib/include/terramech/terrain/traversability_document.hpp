#pragma once
/// @file traversability_document.hpp
/// The documents of a traversability map (docs/json.md, `terrain traversability`): its
/// summary as JSON and as text, and the totals over its cells they report.

#include <cstddef>
#include <string>

#include "terramech/io/json.hpp"
#include "terramech/terrain/traversability.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// The map's totals over its cells.
struct TraversabilityTotals {
  std::size_t go = 0;                  ///< cells the vehicle can cross
  double traversable_fraction = 0.0;   ///< go cells over all cells [-]
  double mean_energy_per_metre = 0.0;  ///< over the go cells [J/m]; 0 without any
  double max_energy_per_metre = 0.0;   ///< over the go cells [J/m]
};

/// The totals of `map`.
[[nodiscard]] TraversabilityTotals traversability_totals(const TraversabilityMap& map);

/// The summary of the map of `vehicle` with `options` on the DEM named `dem` as JSON: the
/// evaluation, the baseline [m], the rock height, each soil's limits (slopes in radians), the
/// cells per verdict and the totals (energy per metre in J/m); `map_file` is the GeoTIFF the
/// map was written to, or null.
[[nodiscard]] json::Value traversability_json(const TraversabilityMap& map, const Vehicle& vehicle,
                                              const TraversabilityOptions& options,
                                              const std::string& dem, const json::Value& map_file);

/// The summary as text (slopes in degrees, energy per metre in J/m), for the map written to
/// `map_file`; `rocks_listed` says whether a rock list was checked.
[[nodiscard]] std::string traversability_text(const TraversabilityMap& map, const Vehicle& vehicle,
                                              const TraversabilityOptions& options,
                                              const std::string& dem, const std::string& map_file,
                                              bool rocks_listed);

}  // namespace terramech
