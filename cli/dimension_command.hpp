#pragma once
// `terramech dimension`: motor torque, power and energy from RPAT's standard test cases, with
// its uncertainty factors and a margin (docs/traverse.md, "Dimensioning").

#include <CLI/CLI.hpp>

#include <string>

#include "command_info.hpp"
#include "common.hpp"

namespace terramech::cli {

struct DimensionOptions {
  std::string vehicle;
  std::string vehicle_dir;
  std::string soil;
  std::string soil_dir;
  std::string cases = "rpat";
  std::string dt = "0.1 s";
  app::EvaluationInputs evaluation;  // the speed, equilibrium, wheel model and multipass
  std::string format;                // empty: from -o's extension, else text
  std::string output;
};

/// `terramech dimension`, as the top-level help lists it.
inline constexpr CommandInfo kDimensionCommand{
    "dimension",
    "Motor torque, power and energy to design for, from RPAT's test cases with its uncertainty "
    "factors and a margin"};

/// Declares the `dimension` subcommand; returns it.
CLI::App* setup_dimension(CLI::App& app, DimensionOptions& options);

/// Runs the cases and prints or writes the table; returns the exit status.
/// @throws InputError for bad input
int run_dimension(const DimensionOptions& options);

}  // namespace terramech::cli
