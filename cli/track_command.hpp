#pragma once
// `terramech track`: the Bekker track calculator (uniform pressure).

#include <CLI/CLI.hpp>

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

/// Declares the `track` subcommand and its options on `app`; returns it.
CLI::App* setup_track(CLI::App& app, TrackOptions& options);

/// Runs the calculator and prints its output; returns the exit status.
/// @throws InputError for bad input
int run_track(const TrackOptions& options);

}  // namespace terramech::cli
