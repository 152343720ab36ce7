#pragma once
/// @file report.hpp
/// The one-shot performance report: a vehicle on one or more soils, on one or more slopes,
/// at its operating point; rendered as text, JSON (docs/json.md), CSV, Markdown or HTML.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "terramech/io/json.hpp"
#include "terramech/performance/maneuverability.hpp"
#include "terramech/performance/vehicle_mfp.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/report/curve.hpp"
#include "terramech/report/report_dimensioning.hpp"
#include "terramech/report/uncertainty.hpp"
#include "terramech/rocks/rock_site.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// What to report.
/// A value of the vehicle file replaced for a what-if run (`report --mass/--gravity/--body`):
/// `mass` [kg], `gravity` [m/s^2] or `body`, with the file's value and the one used.
struct WhatIf {
  std::string key;
  json::Value file, used;
};

struct ReportRequest {
  Vehicle vehicle;
  std::vector<WhatIf> what_if;      ///< the vehicle's values replaced, for the outputs to say
  std::vector<Soil> soils;          ///< compared side by side when more than one
  std::vector<double> slopes{0.0};  ///< [rad]
  PerformanceOptions options;       ///< `slope` is overridden by each of `slopes`
  bool curves = false;              ///< compute the curves the HTML report plots
  /// For the mean free path; empty: Viking Lander 2's (Mars) for a vehicle on Mars, and no
  /// mean free path elsewhere (the project has no rock law of another body yet).
  std::optional<RockSite> rocks;
  MfpMode mfp_mode = MfpMode::physical;
  /// Sample the soils' uncertain parameters (`report --uncertainty N`); every soil must have
  /// uncertainty entries.
  std::optional<UncertaintyRequest> uncertainty;
  /// RPAT-style dimensioning with these factors (`report --dimensioning`).
  std::optional<DimensioningFactors> dimensioning;
};

/// Figures of one soil that do not depend on the slope.
struct SoilSummary {
  Soil soil;
  MaxSlope max_slope;
  std::vector<CurvePoint> drawbar_pull_vs_slip;   ///< DP/W [-] against slip [-], first slope
  std::vector<CurvePoint> drawbar_pull_vs_slope;  ///< DP/W at the slip limit against slope [deg]
  /// Operating-point electrical power [W] against slope [deg]; invalid where there is no
  /// operating point or its slip exceeds the slip limit.
  std::vector<CurvePoint> power_vs_slope;
  std::vector<CurvePoint> torque_vs_slope;  ///< largest torque per driven wheel [N m]
  /// DP/W against slip at further requested slopes [rad] (SoilCurves).
  std::vector<std::pair<double, std::vector<CurvePoint>>> drawbar_pull_vs_slip_at;
  /// Skid steering on level ground, for a vehicle whose steering type is skid.
  std::optional<SkidSteering> skid;
  std::string steering_note;  ///< why `skid` is missing for a skid-steered vehicle
};

/// One evaluated case.
struct ReportCase {
  std::size_t soil = 0;  ///< index into Report::soils
  double slope = 0.0;    ///< [rad]
  VehiclePerformance performance;
};

/// A built report, ready to render.
struct Report {
  Vehicle vehicle;
  std::vector<WhatIf> what_if;  ///< from the request
  PerformanceOptions options;
  RockSite rocks;
  MfpMode mfp_mode = MfpMode::physical;
  /// Empty when the vehicle file lacks the geometry (length, width, and wheels or clearance).
  std::optional<VehicleMfp> mean_free_path;
  std::string mean_free_path_note;  ///< why it is missing
  /// Ackermann or four-wheel steering: the turning radius from the vehicle file's geometry.
  std::optional<double> steered_turning_radius;
  std::string steering_note;  ///< why it is missing for a vehicle with steered wheels
  std::vector<SoilSummary> soils;
  std::vector<ReportCase> cases;  ///< soil-major: every slope of soil 0, then of soil 1, ...
  std::size_t slopes = 1;         ///< slopes per soil
  std::optional<ReportUncertainty> uncertainty;    ///< the bands, when requested
  std::optional<ReportDimensioning> dimensioning;  ///< when requested
};

/// Evaluates every case of the request.
/// @throws InputError for invalid options
[[nodiscard]] Report build_report(const ReportRequest& request);

/// The JSON contract: one object per case, or an array of them when there are several.
[[nodiscard]] json::Value report_json(const Report& report);
/// Writes report_json(report).dump() to `out` one case at a time, so that a sweep of many
/// slopes never holds the whole document in memory.
void write_report_json(const Report& report, std::ostream& out);
/// A readable report with units, for a terminal.
[[nodiscard]] std::string report_text(const Report& report);
/// The same content as Markdown tables.
[[nodiscard]] std::string report_markdown(const Report& report);
/// One row per case with a fixed set of columns.
[[nodiscard]] std::string report_csv(const Report& report);
/// One self-contained HTML file with SVG plots (needs the curves of the request).
[[nodiscard]] std::string report_html(const Report& report);

}  // namespace terramech
