#pragma once
/// @file terrain.hpp
/// The terrain commands' inputs and results (docs/terrain.md): a synthetic site's settings
/// (`terrain generate`), a DEM's statistics (`terrain stats`), and where a vehicle can go on a
/// DEM and at what energy per metre (`terrain traversability`).

#include <optional>
#include <string>
#include <vector>

#include "terramech/app/document.hpp"
#include "terramech/app/fields.hpp"
#include "terramech/app/inputs.hpp"
#include "terramech/terrain/grid.hpp"
#include "terramech/terrain/site.hpp"
#include "terramech/terrain/traversability.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech::app {

/// The settings of a synthetic site, as given.
struct SiteInputs {
  std::string size = "64 m";
  std::string size_y;  ///< empty: as size
  std::string resolution = "5 cm";
  double hurst = 0.7;
  std::string rms = "20 cm";
  std::string seed = "7";  ///< a whole number, 0 to 2^64 - 1
  std::string craters = "none";
  std::string crater_min = "1 m";
  std::string crater_max = "20 m";
  std::string rocks = "none";
  std::string rock_min = "10 cm";
  std::string rock_max = "3 m";
  std::string soil_rules;  ///< the soil-map rules (YAML)
  std::string soil_dir;
};

/// The table of SiteInputs (`soil_rules` is the field `soil_map`).
[[nodiscard]] Fields fields(SiteInputs& inputs);

/// The site's options, its soil rules read and their soils found.
/// @throws InputError for bad input
[[nodiscard]] SiteOptions site_options(SiteInputs inputs);

/// The inputs of `terrain info`, as given.
struct TerrainInfoInputs {
  std::string dem;  ///< the DEM's path, or the name of `grid`
  /// The DEM given in memory: used instead of reading `dem`, which only names it.
  std::optional<HeightGrid> grid;
};

/// The formats of `terrain info`, the default first.
inline const std::vector<std::string> kTerrainInfoFormats{"text", "json"};

/// The table of TerrainInfoInputs.
[[nodiscard]] Fields fields(TerrainInfoInputs& inputs);

/// What the DEM is (as gdalinfo says it): its size and cells, extent [m], CRS (name, authority
/// code and WKT), the number of nodata cells and the range of the heights [m], as a document
/// in `format` (one of kTerrainInfoFormats).
/// @throws InputError for a DEM that cannot be read
[[nodiscard]] Document terrain_info(TerrainInfoInputs inputs, const std::string& format);

/// The inputs of `terrain stats`, as given.
struct TerrainStatsInputs {
  std::string dem;  ///< the DEM's path, or the name of `grid`
  /// The DEM given in memory (the Python package's height arrays): used instead of reading
  /// `dem`, which only names it.
  std::optional<HeightGrid> grid;
  std::string craters_csv;
  std::string rocks_csv;
  std::string baseline;  ///< empty: the default baseline
};

/// The formats of `terrain stats`, the default first.
inline const std::vector<std::string> kTerrainStatsFormats{"text", "json", "csv"};

/// The table of TerrainStatsInputs.
[[nodiscard]] Fields fields(TerrainStatsInputs& inputs);

/// The DEM's statistics as a document in `format` (one of kTerrainStatsFormats).
/// @throws InputError for bad input
[[nodiscard]] Document terrain_stats(TerrainStatsInputs inputs, const std::string& format);

/// The inputs of `terrain traversability`, as given.
struct TraversabilityInputs {
  std::string dem;  ///< the DEM's path, or the name of `grid`
  /// The DEM given in memory: used instead of reading `dem`, which only names it.
  std::optional<HeightGrid> grid;
  std::string vehicle;
  std::string vehicle_dir;
  SoilOrMapInputs soil;  ///< one soil, or a soil map of the DEM's grid
  std::string rocks_csv;
  std::string baseline;         ///< empty: the wheelbase
  EvaluationInputs evaluation;  ///< the speed, equilibrium, wheel model and multipass
};

/// The table of TraversabilityInputs.
[[nodiscard]] Fields fields(TraversabilityInputs& inputs);

/// A traversability map with the vehicle and settings it was made for.
struct TraversabilityRun {
  Vehicle vehicle;
  TraversabilityOptions options;
  TraversabilityMap map;
  HeightGrid dem;  ///< the DEM the map is of (its pictures shade it)
};

/// The map.
/// @throws InputError for bad input
[[nodiscard]] TraversabilityRun traversability(TraversabilityInputs inputs);

}  // namespace terramech::app
