#pragma once
// `terramech track`: the Bekker track calculator (uniform pressure).

#include <CLI/CLI.hpp>

#include "command_info.hpp"
#include "common.hpp"
#include "output_options.hpp"

namespace terramech::cli {

struct TrackOptions {
  SoilOptions soil;
  GravityOptions gravity;
  std::string length;
  std::string width;
  std::string load;
  std::string slip;
  GrouserOptions grousers;
  OutputOptions out;
};

/// `terramech track`, as the top-level help lists it.
inline constexpr CommandInfo kTrackCommand{
    "track", "Bekker track under uniform pressure: sinkage, resistances, thrust and drawbar pull"};

/// Declares the `track` subcommand and its options on `app`; returns it.
CLI::App* setup_track(CLI::App& app, TrackOptions& options);

/// Runs the calculator and prints its output; returns the exit status.
/// @throws InputError for bad input
int run_track(const TrackOptions& options);

}  // namespace terramech::cli
