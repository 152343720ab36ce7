#pragma once
// `terramech drive`: a quasi-static rover traverse over a DEM (docs/traverse.md).

#include <CLI/CLI.hpp>

#include <string>

#include "command_info.hpp"
#include "terramech/app/drive.hpp"

namespace terramech::cli {

/// `drive`'s inputs (terramech/app/drive.hpp), and where its results go.
struct DriveCommandOptions {
  app::DriveInputs inputs;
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
