#pragma once
// `terramech report`: a vehicle on one or more soils, on one or more slopes, at its operating
// point, as text, JSON, CSV, Markdown or HTML.

#include <CLI/CLI.hpp>

#include <string>

#include "command_info.hpp"
#include "terramech/app/report.hpp"

namespace terramech::cli {

/// `report`'s inputs (terramech/app/report.hpp), and where the report goes.
struct ReportOptions {
  app::ReportInputs inputs;
  std::string format;
  std::string output;
};

/// `terramech report`, as the top-level help lists it.
inline constexpr CommandInfo kReportCommand{
    "report",
    "Performance report of a vehicle on one or more soils: resistances, thrust, drawbar pull, "
    "operating point, maximum slope"};

/// Declares the `report` subcommand and its options on `app`; returns it.
CLI::App* setup_report(CLI::App& app, ReportOptions& options);

/// Builds and writes the report; returns the exit status.
/// @throws InputError for bad input
int run_report(const ReportOptions& options);

}  // namespace terramech::cli
