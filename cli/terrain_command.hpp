#pragma once
// `terramech terrain generate|stats|render|traversability`: synthetic and real terrain
// (docs/terrain.md).

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "command_info.hpp"
#include "common.hpp"
#include "terramech/io/json.hpp"
#include "terramech/terrain/grid.hpp"
#include "terramech/terrain/site.hpp"
#include "terramech/terrain/traversability.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech::cli {

struct TerrainGenerateOptions {
  std::string size = "64 m";
  std::string size_y;  // empty: as --size
  std::string resolution = "5 cm";
  double hurst = 0.7;
  std::string rms = "20 cm";
  std::string seed = "7";  // a whole number, 0 to 2^64 - 1
  std::string craters = "none";
  std::string crater_min = "1 m";
  std::string crater_max = "20 m";
  std::string rocks = "none";
  std::string rock_min = "10 cm";
  std::string rock_max = "3 m";
  std::string soil_rules;
  std::string soil_map_output;
  std::string soil_dir;
  std::string rocks_csv;
  std::string craters_csv;
  std::string output;
  Format format = Format::text;
};

struct TerrainStatsOptions {
  std::string dem;  // the DEM's path, or the name of `grid`
  /// The DEM given in memory (the Python module's height arrays): used instead of reading
  /// `dem`, which only names it.
  std::optional<HeightGrid> grid;
  std::string craters_csv;
  std::string rocks_csv;
  std::string baseline;  // empty: the default baseline
  std::string format;    // empty: from -o's extension, else text
  std::string output;
};

struct TerrainTraversabilityOptions {
  std::string dem;  // the DEM's path, or the name of `grid`
  /// The DEM given in memory (the Python module's height arrays): used instead of reading
  /// `dem`, which only names it.
  std::optional<HeightGrid> grid;
  std::string vehicle;
  std::string vehicle_dir;
  std::string soil;
  std::string soil_map;
  std::string soil_dir;
  std::string rocks_csv;
  std::string baseline;  // empty: the wheelbase
  WheelModelOptions wheel;
  std::string speed;
  std::string output;
  Format format = Format::text;
};

struct TerrainRenderOptions {
  std::string dem;
  std::string soil_map;
  std::string craters_csv;
  std::string rocks_csv;
  std::string output;
};

struct TerrainOptions {
  TerrainGenerateOptions generate;
  TerrainStatsOptions stats;
  TerrainTraversabilityOptions traversability;
  TerrainRenderOptions render;
};

/// `terramech terrain`, as the top-level help lists it.
inline constexpr CommandInfo kTerrainCommand{"terrain",
                                             "Synthetic and real terrain: generate a site, its "
                                             "statistics, a rendering, a traversability map"};

/// Declares `terrain` and its subcommands on `app`; returns it.
CLI::App* setup_terrain(CLI::App& app, TerrainOptions& options);

/// Runs the subcommand of `terrain` that was given; returns the exit status.
/// @throws InputError for bad input
int run_terrain(const CLI::App& terrain, const TerrainOptions& options);

/// The site that `terrain generate` with `options` makes (its outputs aside).
/// @throws InputError naming the option, for bad input
[[nodiscard]] SiteOptions site_options(const TerrainGenerateOptions& options);
/// `terrain generate`.
int run_terrain_generate(const TerrainGenerateOptions& options);
/// `terrain stats`.
int run_terrain_stats(const TerrainStatsOptions& options);
/// `terrain traversability`.
int run_terrain_traversability(const TerrainTraversabilityOptions& options);

/// The traversability map of `terrain traversability` (its output aside), with the vehicle and
/// the options it was made with.
struct TraversabilityRun {
  Vehicle vehicle;
  TraversabilityOptions options;
  TraversabilityMap map;
};

/// The map's totals over its cells.
struct TraversabilityTotals {
  std::size_t go = 0;                  ///< cells the vehicle can cross
  double traversable_fraction = 0.0;   ///< go cells over all cells [-]
  double mean_energy_per_metre = 0.0;  ///< over the go cells [J/m]; 0 without any
  double max_energy_per_metre = 0.0;   ///< over the go cells [J/m]
};

/// Reads the inputs `options` name (or takes its grid) and makes the map; writes nothing.
/// @throws InputError for bad input
[[nodiscard]] TraversabilityRun traversability_run(const TerrainTraversabilityOptions& options);

/// The totals of `map`.
[[nodiscard]] TraversabilityTotals traversability_totals(const TraversabilityMap& map);

/// The JSON of `terrain traversability --format json` for `run` on `dem` (its name), the map
/// written to `map_file` (a path, or null when none is).
[[nodiscard]] json::Value traversability_json(const TraversabilityRun& run, const std::string& dem,
                                              const json::Value& map_file);
/// `terrain render`.
int run_terrain_render(const TerrainRenderOptions& options);

}  // namespace terramech::cli
