#pragma once
/// @file render_page.hpp
/// The HTML page of `terrain render` (docs/terrain.md, "Rendering"): one self-contained page
/// with a DEM's shaded relief (its soils in colour, with their swatches), its statistics and
/// plots of its heights, slopes, variogram and crater and rock size-frequencies.

#include <string>
#include <vector>

#include "terramech/io/svg_plot.hpp"
#include "terramech/terrain/feature_csv.hpp"
#include "terramech/terrain/grid.hpp"
#include "terramech/terrain/terrain_stats.hpp"

namespace terramech {

/// A crater or rock list as the page shows it.
struct PageFeatures {
  std::string name;   ///< "craters" or "rocks": the key and name of its row
  std::string row;    ///< its row of the statistics table: the count and the law it records
  io::PlotSpec plot;  ///< its cumulative size-frequency plot, N(>=D) [1/m^2] against D [m]
};

/// The crater list as the page shows it; `site_area` [m^2] is the DEM's, for a list that
/// records no area of its own.
[[nodiscard]] PageFeatures crater_page_features(const CraterList& list, double site_area);

/// The rock list as the page shows it, as crater_page_features.
[[nodiscard]] PageFeatures rock_page_features(const RockList& list, double site_area);

/// The page of the DEM `dem` read from `dem_name` (its file name is the title), with its soils
/// from `soil_map_name` when `soils` is not null (on the DEM's grid), its statistics `stats`
/// and the `features` of its crater and rock lists. The relief is at most 1024 pixels a side.
[[nodiscard]] std::string render_page(const std::string& dem_name, const HeightGrid& dem,
                                      const std::string& soil_map_name, const SoilMap* soils,
                                      const TerrainStatistics& stats,
                                      const std::vector<PageFeatures>& features);

}  // namespace terramech
