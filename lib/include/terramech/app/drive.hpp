#pragma once
/// @file drive.hpp
/// `drive`: a quasi-static rover traverse over a DEM (docs/traverse.md), from the vehicle, the
/// DEM, a soil or a soil map, and the stop (a distance, a duration or waypoints).

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "terramech/app/document.hpp"
#include "terramech/app/fields.hpp"
#include "terramech/app/inputs.hpp"
#include "terramech/route/route_document.hpp"
#include "terramech/terrain/grid.hpp"
#include "terramech/traverse/drive.hpp"
#include "terramech/traverse/drive_page.hpp"

namespace terramech::app {

/// The inputs of `drive`, as given.
struct DriveInputs {
  std::string vehicle;
  std::string vehicle_dir;
  std::string terrain;  ///< the DEM's path, or the name of `dem`
  /// The DEM given in memory (the Python package's height arrays): used instead of reading
  /// `terrain`, which only names it.
  std::optional<HeightGrid> dem;
  SoilOrMapInputs soil;  ///< one soil, or a soil map of the DEM's grid
  std::string start;     ///< "X,Y" in map metres; with `route`, empty (the route's first point)
  std::string heading;   ///< empty: 0, or with `route` towards its point a lookahead away
  std::string distance;
  std::string duration;
  std::string waypoints;  ///< CSV: x [m],y [m]
  std::string route;      ///< a route's JSON or GeoJSON (`terramech route`), followed as a path
  /// A planned route given in memory: used instead of reading `route`, which only names it.
  std::optional<RoutePlan> route_plan;
  std::string lookahead;  ///< the route follower's lookahead; empty: 1 m
  std::string skid;       ///< right minus left ground speed
  std::string dt = "0.1 s";
  EvaluationInputs evaluation;  ///< the speed, equilibrium, wheel model and multipass
  bool exact_wheels = false;
  std::string passes_in;  ///< the pass map of earlier traverses
  /// The steps the documents list: all, none, every:N or every:DISTANCE (StepSelection); the
  /// simulation and the summary are the same whichever.
  std::string steps = "all";
  /// Called after each simulated step with that step's time [s] (DriveOptions::on_step).
  std::function<void(double)> on_step{};
};

/// `steps` read as a selection (`all`, `none`, `every:N` with N a whole number >= 1, or
/// `every:DISTANCE` with DISTANCE a length with its unit, such as `every:1 m`).
/// @throws InputError naming the option, what it allows and what was given
[[nodiscard]] StepSelection step_selection(const std::string& steps);

/// The formats of `drive`, the default first.
inline const std::vector<std::string> kDriveFormats{"text", "json", "csv", "html"};

/// The table of DriveInputs.
[[nodiscard]] Fields fields(DriveInputs& inputs);

/// A traverse and what its documents need.
struct DriveRun {
  Vehicle vehicle;
  DriveOptions options;
  HeightGrid dem;
  SoilMap map;
  DriveResult result;
  std::string terrain;  ///< the DEM's name in the documents
  StepSelection steps;  ///< the steps the documents list
};

/// Drives the vehicle.
/// @throws InputError for bad input
[[nodiscard]] DriveRun drive(DriveInputs inputs);

/// The traverse as a document in `format` (one of kDriveFormats).
[[nodiscard]] Document drive_document(const DriveRun& run, const std::string& format);

/// The bytes of rendered(drive_document(run, format)) handed to `sink`, the JSON in pieces of
/// about 64 kB without its tree (write_drive_json): for a face that writes the document out
/// rather than reads it.
/// @throws InputError as drive_document does, before anything is handed to the sink
void write_drive_document(const DriveRun& run, const std::string& format,
                          const std::function<void(std::string_view)>& sink);

}  // namespace terramech::app
