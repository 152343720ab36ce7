#pragma once
// `terramech terrain generate|info|stats|render|traversability`: synthetic and real terrain
// (docs/terrain.md).

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "command_info.hpp"
#include "common.hpp"
#include "terramech/app/terrain.hpp"
#include "terramech/io/json.hpp"
#include "terramech/terrain/grid.hpp"
#include "terramech/terrain/site.hpp"
#include "terramech/terrain/traversability.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech::cli {

/// `terrain generate`: the site's settings (terramech/app/terrain.hpp) and its outputs.
struct TerrainGenerateOptions {
  app::SiteInputs site;
  std::string soil_map_output;
  std::string rocks_csv;
  std::string craters_csv;
  std::string output;
  Format format = Format::text;
};

/// `terrain info`: its inputs and where the result goes.
struct TerrainInfoOptions {
  app::TerrainInfoInputs inputs;
  std::string format;  // empty: from -o's extension, else text
  std::string output;
};

/// `terrain stats`: its inputs and where the result goes.
struct TerrainStatsOptions {
  app::TerrainStatsInputs inputs;
  std::string format;  // empty: from -o's extension, else text
  std::string output;
};

/// `terrain traversability`: its inputs and the map's file.
struct TerrainTraversabilityOptions {
  app::TraversabilityInputs inputs;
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
  TerrainInfoOptions info;
  TerrainStatsOptions stats;
  TerrainTraversabilityOptions traversability;
  TerrainRenderOptions render;
};

/// `terramech terrain`, as the top-level help lists it.
inline constexpr CommandInfo kTerrainCommand{"terrain",
                                             "Synthetic and real terrain: generate a site, what a "
                                             "DEM is, its statistics, a rendering, a "
                                             "traversability map"};

/// Declares `terrain` and its subcommands on `app`; returns it.
CLI::App* setup_terrain(CLI::App& app, TerrainOptions& options);

/// Runs the subcommand of `terrain` that was given; returns the exit status.
/// @throws InputError for bad input
int run_terrain(const CLI::App& terrain, const TerrainOptions& options);

/// `terrain generate`.
int run_terrain_generate(const TerrainGenerateOptions& options);
/// `terrain info`.
int run_terrain_info(const TerrainInfoOptions& options);
/// `terrain stats`.
int run_terrain_stats(const TerrainStatsOptions& options);
/// `terrain traversability`.
int run_terrain_traversability(const TerrainTraversabilityOptions& options);

/// `terrain render`.
int run_terrain_render(const TerrainRenderOptions& options);

}  // namespace terramech::cli
