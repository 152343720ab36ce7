#pragma once
// `terramech soil ...`: list, show, add, set, rename, remove, validate, import, export and
// diff soils of a soil directory.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "command_info.hpp"

namespace terramech::cli {

struct SoilCommandOptions {
  std::string soil_dir;
  std::string format;              // empty: from -o's extension, else the first format
  std::string output;              // -o of list, show and export; empty: standard output
  std::vector<std::string> words;  // ids, files, KEY=VALUE pairs, per subcommand
  std::string directory;           // validate [DIR]
  bool replace = false;            // import --replace
  std::string wait;                // --wait SECONDS for the database lock; empty: the default
};

/// `terramech soil`, as the top-level help lists it.
inline constexpr CommandInfo kSoilCommand{
    "soil", "List, show, add, change, rename, remove, validate, import, export and compare soils"};

/// Declares `soil` and its subcommands on `app`; returns it.
CLI::App* setup_soil(CLI::App& app, SoilCommandOptions& options);

/// Runs the chosen subcommand of `soil` (the one parsed under `soil_app`).
/// @throws InputError for bad input
int run_soil(const CLI::App& soil_app, const SoilCommandOptions& options);

}  // namespace terramech::cli
