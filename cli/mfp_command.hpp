#pragma once
// `terramech mfp`: the mean free path among rocks (RMPET section 3.2).

#include <CLI/CLI.hpp>

#include <string>

#include "command_info.hpp"
#include "terramech/app/mfp.hpp"

namespace terramech::cli {

/// `mfp`'s inputs (terramech/app/mfp.hpp), and where its result goes.
struct MfpOptions {
  app::MfpInputs inputs;
  std::string format;  // empty: from -o's extension, else text
  std::string output;  // -o; empty: standard output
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
