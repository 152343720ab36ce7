#pragma once
// `terramech fit`: soil parameters fitted to measured single-wheel tests (docs/fit.md).

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "command_info.hpp"
#include "terramech/app/fit.hpp"

namespace terramech::cli {

/// `fit`'s inputs (terramech/app/fit.hpp), its report's format and the fitted soil file.
struct FitCommandOptions {
  app::FitInputs inputs;
  std::string format = "text";
  std::string output;  // the fitted soil file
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
