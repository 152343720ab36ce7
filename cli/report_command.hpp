#pragma once
// `terramech report`: a vehicle on one or more soils, on one or more slopes, at its operating
// point, as text, JSON, CSV, Markdown or HTML.

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "command_info.hpp"
#include "terramech/report/report.hpp"

namespace terramech::cli {

struct ReportOptions {
  std::string vehicle;
  std::string vehicle_dir;
  // What-if overrides of the vehicle file; empty: the file's value.
  std::string body;     // earth, mars or moon: its gravity (and rock law)
  std::string gravity;  // an acceleration (the body becomes custom)
  std::string mass;     // a mass
  std::vector<std::string> soils;
  std::string soil_dir;
  std::string slope = "0";
  std::string speed;
  std::string slip;
  std::string slip_limit;
  std::string efficiency;
  std::string other_resistance;
  bool no_multipass = false;
  bool multipass = false;   // given: in the ruts even where the vehicle file's evaluation says not
  std::string equilibrium;  // empty: the vehicle file's evaluation section, else common
  std::string rocks;        // empty: the default of the vehicle's body
  std::string model;        // empty: kDefaultWheelModel
  std::string bulldozing;   // empty: onset
  std::string format;
  std::string output;
  std::string uncertainty;  // empty: no sampling; else the number of samples
  std::string seed;         // empty: 1
  std::string sampling;     // empty: latin-hypercube
  bool dimensioning = false;
  std::vector<std::string> factors;  // KEY=VALUE overrides of the dimensioning factors
};

/// `terramech report`, as the top-level help lists it.
inline constexpr CommandInfo kReportCommand{
    "report",
    "Performance report of a vehicle on one or more soils: resistances, thrust, drawbar pull, "
    "operating point, maximum slope"};

/// Declares the `report` subcommand and its options on `app`; returns it.
CLI::App* setup_report(CLI::App& app, ReportOptions& options);

/// The library's request for the report the options ask for: the vehicle and soils loaded,
/// the what-if overrides and the vehicle file's evaluation section applied, every option
/// parsed (SI units; slopes [rad]). The curves are not requested (`curves` is false).
/// @throws InputError for bad input
[[nodiscard]] ReportRequest make_report_request(const ReportOptions& options);

/// As make_report_request(options), with the vehicle already loaded (`options.vehicle` and
/// `options.vehicle_dir` unused) and, unless empty, the soils (`options.soils` unused): the
/// Python module's report of loaded objects.
/// @throws InputError for bad input
[[nodiscard]] ReportRequest make_report_request(const ReportOptions& options, Vehicle vehicle,
                                                std::optional<std::vector<Soil>> soils);

/// Builds and writes the report; returns the exit status.
/// @throws InputError for bad input
int run_report(const ReportOptions& options);

}  // namespace terramech::cli
