#pragma once
/// @file traversability_document.hpp
/// The documents of a traversability map (docs/json.md, `terrain traversability`): its
/// summary as JSON and as text, and the totals over its cells they report.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "terramech/io/json.hpp"
#include "terramech/terrain/raster_io.hpp"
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

/// The map as the three bands of its GeoTIFF: `traversable` (1 go, 0 not), `energy_per_metre`
/// [J/m] (nodata -1 where no-go) and `verdict` (the CellVerdict codes 0 to 4).
[[nodiscard]] std::vector<RasterLayer> traversability_layers(const TraversabilityMap& map);

/// The colour of a no-go verdict in the map's pictures (Okabe-Ito: too steep vermillion, rock
/// near-black, soil reddish purple; nodata kNodataColour); go cells take the cost's colour
/// (cost_colour).
[[nodiscard]] std::array<std::uint8_t, 3> verdict_colour(CellVerdict verdict);

/// The colour of a cost `u` in [0, 1] (the lowest to the highest energy per metre of the go
/// cells): io::viridis, the scale of every map and of the 3-D view.
[[nodiscard]] std::array<std::uint8_t, 3> cost_colour(double u);

/// The map as RGB, 3 bytes a cell of `dem` (the map's grid): each cell's colour (verdict_colour,
/// or cost_colour of its energy per metre) times its hillshade, brightened to 0.45 + 0.55 g/255
/// so that the colours stay readable; a hole unshaded.
/// @throws InputError when the DEM's grid is not the map's
[[nodiscard]] std::vector<std::uint8_t> traversability_rgb(const TraversabilityMap& map,
                                                           const HeightGrid& dem);

/// One self-contained page: the summary (`summary_text`, traversability_text's), the map drawn
/// over the hillshade (at most 1024 pixels a side, block means of the cells' colours), its
/// legend (a swatch, the verdict and its cells per verdict) and the cost's colour bar with its
/// range [J/m].
[[nodiscard]] std::string traversability_page(const TraversabilityMap& map, const HeightGrid& dem,
                                              const Vehicle& vehicle, const std::string& dem_name,
                                              const std::string& summary_text);

}  // namespace terramech
