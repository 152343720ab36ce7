#pragma once
// `terramech vehicle list|show ID|validate [DIR]`.

#include <CLI/CLI.hpp>

#include <string>

#include "command_info.hpp"

namespace terramech::cli {

struct VehicleCommandOptions {
  std::string vehicle_dir;
  std::string id;
  std::string directory;
  std::string format;  // list: empty from -o's extension, else text
  std::string output;  // list -o; empty: standard output
};

/// `terramech vehicle`, as the top-level help lists it.
inline constexpr CommandInfo kVehicleCommand{"vehicle", "List, show and validate vehicles"};

/// Declares `vehicle` and its subcommands on `app`; returns it.
CLI::App* setup_vehicle(CLI::App& app, VehicleCommandOptions& options);

/// Runs the chosen subcommand of `vehicle`.
/// @throws InputError for bad input
int run_vehicle(const CLI::App& vehicle_app, const VehicleCommandOptions& options);

}  // namespace terramech::cli
