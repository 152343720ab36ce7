#pragma once
// `terramech mfp`: the mean free path among rocks (RMPET section 3.2).

#include <CLI/CLI.hpp>

#include <string>

#include "command_info.hpp"

namespace terramech::cli {

struct MfpOptions {
  std::string vehicle;
  std::string vehicle_dir;
  std::string diagonal;
  std::string length;
  std::string max_rock_height;
  std::string min_diameter;
  std::string rocks = "vl2";
  std::string heights;
  std::string mode = "physical";
  std::string friction = "0.7";
  bool table = false;
  std::string area = "25";
  bool scale_sweep = false;
  std::string monte_carlo;  ///< empty unless --monte-carlo was given
  std::string seed = "1";   // a whole number, 0 to 2^64 - 1
  std::string format;       // empty: from -o's extension, else text
  std::string output;       // -o; empty: standard output
};

/// `terramech mfp`, as the top-level help lists it.
inline constexpr CommandInfo kMfpCommand{
    "mfp",
    "Mean free path among rocks: how far a vehicle drives before it meets a rock it cannot cross"};

/// Declares `mfp` on `app`; returns it.
CLI::App* setup_mfp(CLI::App& app, MfpOptions& options);

/// Computes and prints; returns the exit status.
/// @throws InputError for bad input
int run_mfp(const MfpOptions& options);

}  // namespace terramech::cli
