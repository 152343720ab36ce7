#pragma once
// `terramech drive`: a quasi-static rover traverse over a DEM (docs/traverse.md).

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "command_info.hpp"
#include "common.hpp"
#include "terramech/terrain/grid.hpp"

namespace terramech::cli {

struct DriveCommandOptions {
  std::string vehicle;
  std::string vehicle_dir;
  std::string terrain;  // the DEM's path, or the name of `dem`
  /// The DEM given in memory (the Python module's height arrays): used instead of reading
  /// `terrain`, which only names it.
  std::optional<HeightGrid> dem;
  std::string soil;
  std::string soil_map;
  std::string soil_dir;
  std::string start;  // "X,Y" in map metres
  std::string heading = "0";
  std::string distance;
  std::string duration;
  std::string waypoints;  // CSV: x [m],y [m]
  std::string speed = "5 cm/s";
  std::string skid;  // right minus left ground speed
  std::string dt = "0.1 s";
  std::string equilibrium = "local";
  WheelModelOptions wheel;
  bool no_multipass = false;
  bool exact_wheels = false;
  std::string passes_in;   // pass map of earlier traverses
  std::string passes_out;  // the pass map afterwards (GeoTIFF)
  std::string format;      // empty: from -o's extension, else text
  std::string output;
};

/// `terramech drive`, as the top-level help lists it.
inline constexpr CommandInfo kDriveCommand{
    "drive",
    "Drive a rover over a DEM: quasi-static traverse with wheel placement, local force equilibrium "
    "and Horn's odometry (RPAT)"};

/// Declares the `drive` subcommand; returns it.
CLI::App* setup_drive(CLI::App& app, DriveCommandOptions& options);

/// Runs the traverse and prints or writes it; returns the exit status.
/// @throws InputError for bad input
int run_drive(const DriveCommandOptions& options);

}  // namespace terramech::cli
