#pragma once
// `terramech compare`: the wheel models against measured single-wheel tests.

#include <CLI/CLI.hpp>

#include <string>

#include "command_info.hpp"
#include "terramech/app/compare.hpp"

namespace terramech::cli {

/// `compare`'s inputs (terramech/app/compare.hpp), and where its result goes.
struct CompareOptions {
  app::CompareInputs inputs;
  std::string format;  // empty: text, or from the -o file's extension
  std::string output;
};

/// `terramech compare`, as the top-level help lists it.
inline constexpr CommandInfo kCompareCommand{
    "compare",
    "Wheel models against measured single-wheel tests: bias, rmse and largest error per model and "
    "quantity, and every point"};

/// Declares the `compare` subcommand and its options on `app`; returns it.
CLI::App* setup_compare(CLI::App& app, CompareOptions& options);

/// Runs the comparison and prints or writes it; returns the exit status.
/// @throws InputError for bad input
int run_compare(const CompareOptions& options);

}  // namespace terramech::cli
