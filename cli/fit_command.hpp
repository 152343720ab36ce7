#pragma once
// `terramech fit`: soil parameters fitted to measured single-wheel tests (docs/fit.md).

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "command_info.hpp"
#include "common.hpp"

namespace terramech::cli {

struct FitCommandOptions {
  SoilOptions soil;
  std::string data;
  std::string model;  // empty: kDefaultWheelModel
  std::string bulldozing;
  std::string params;               // KEY,KEY,...
  std::vector<std::string> fix;     // KEY=VALUE, each with its unit
  std::vector<std::string> errors;  // QUANTITY=VALUE, each with its unit
  std::string starts;
  std::string format = "text";
  std::string output;
};

/// `terramech fit`, as the top-level help lists it.
inline constexpr CommandInfo kFitCommand{
    "fit",
    "Soil parameters fitted to measured single-wheel tests: values, standard errors, correlations, "
    "and the rmse before and after (docs/fit.md)"};

/// Declares the `fit` subcommand and its options on `app`; returns it.
CLI::App* setup_fit(CLI::App& app, FitCommandOptions& options);

/// Runs the fit and prints it; with -o writes the fitted soil file. Returns the exit status:
/// 0, or 1 when -o was asked but the data cannot identify the parameters (nothing written).
/// @throws InputError for bad input
int run_fit(const FitCommandOptions& options);

}  // namespace terramech::cli
