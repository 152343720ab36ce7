#include "terramech/app/drive.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>

#include "terramech/app/face.hpp"
#include "terramech/app/run_files.hpp"
#include "terramech/error.hpp"
#include "terramech/io/csv_context.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/message.hpp"
#include "terramech/performance/evaluation_document.hpp"
#include "terramech/route/route_document.hpp"
#include "terramech/terrain/feature_csv.hpp"
#include "terramech/terrain/raster_io.hpp"
#include "terramech/traverse/drive_page.hpp"
#include "terramech/units/quantity.hpp"

namespace terramech::app {
namespace {

// "X,Y" in metres (units allowed on each).
std::array<double, 2> parse_point(const std::string& text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
    throw InputError(spelled("--start") +
                     ": expected X,Y in map coordinates (\"12.5,30\" or \"12.5 m,30 m\"), "
                     "got \"" +
                     text + "\"");
  }
  return {option_quantity(spelled("--start"), text.substr(0, comma), QuantityKind::length),
          option_quantity(spelled("--start"), text.substr(comma + 1), QuantityKind::length)};
}

// A pass map: whole counts 0..65535 on the DEM's grid.
std::vector<std::uint16_t> read_passes(const std::string& path, const GridGeometry& dem) {
  const HeightGrid g = read_dem(path);
  if (!same_geometry(g.geometry, dem)) {
    throw InputError(spelled("--passes-in") + ": " + path + ": its grid differs from the DEM's");
  }
  std::vector<std::uint16_t> out;
  out.reserve(g.heights.size());
  for (std::size_t k = 0; k < g.heights.size(); ++k) {
    const double v = g.heights[k];
    if (std::isnan(v)) {
      throw InputError(spelled("--passes-in") + ": " + path + ": cell " + std::to_string(k) +
                       " is nodata; a pass map has a whole number of passes in every cell");
    }
    if (!(v >= 0.0 && v <= 65535.0 && v == std::floor(v))) {
      throw InputError(spelled("--passes-in") + ": " + path + ": cell " + std::to_string(k) +
                       " must be a whole number of passes 0..65535, got " + format_number(v));
    }
    out.push_back(static_cast<std::uint16_t>(v));
  }
  return out;
}

DriveOptions drive_options(const DriveInputs& o, const Vehicle& v, const RoutePlan* plan_in) {
  DriveOptions d;
  const int stops =
      !o.distance.empty() + !o.duration.empty() + !o.waypoints.empty() + !o.route.empty();
  if (stops != 1) {
    throw InputError("drive: give exactly one of " + spelled("--distance") + ", " +
                     spelled("--duration") + ", " + spelled("--waypoints") + " and " +
                     spelled("--route"));
  }
  if (plan_in != nullptr) {
    // The route starts the drive: its first point, heading to where pure pursuit aims, and its
    // other points followed as waypoints (docs/routes.md, "Driving a route").
    if (!o.start.empty()) {
      throw InputError("drive: " + spelled("--route") +
                       " starts at the route's first point; "
                       "leave out " +
                       spelled("--start"));
    }
    const RoutePlan& plan = *plan_in;
    d.start_x = plan.points[0][0];
    d.start_y = plan.points[0][1];
    d.lookahead = o.lookahead.empty() ? 1.0
                                      : option_in_range(spelled("--lookahead"), o.lookahead,
                                                        QuantityKind::length, 0.0, 1e3);
    // Towards the point pure pursuit aims at first: the first route point a lookahead from the
    // start, else the last (a route's first cell moves may double back round a bump, which a
    // heading along the first segment would make the rover sweep wide to follow).
    for (std::size_t k = 1; k < plan.points.size(); ++k) {
      const double dx = plan.points[k][0] - d.start_x, dy = plan.points[k][1] - d.start_y;
      if (dx == 0.0 && dy == 0.0) continue;
      d.heading = std::atan2(dy, dx);
      if (std::hypot(dx, dy) >= d.lookahead) break;
    }
    d.waypoints.assign(plan.points.begin() + 1, plan.points.end());
    d.planned_energy = plan.energy;
  } else if (!o.lookahead.empty()) {
    throw InputError("drive: " + spelled("--lookahead") +
                     " is the route follower's; give it with " + spelled("--route"));
  } else {
    if (o.start.empty()) throw InputError("drive: " + spelled("--start") + " X,Y is required");
    const auto start = parse_point(o.start);
    d.start_x = start[0];
    d.start_y = start[1];
  }
  if (!o.heading.empty()) {
    d.heading = option_quantity(spelled("--heading"), o.heading, QuantityKind::angle);
  }
  if (!std::isfinite(d.heading)) throw InputError(spelled("--heading") + ": must be finite");
  if (!o.waypoints.empty()) d.waypoints = read_waypoints_csv(o.waypoints);
  if (!o.distance.empty()) {
    d.distance = option_in_range(spelled("--distance"), o.distance, QuantityKind::length, 0.0, 1e6);
  }
  if (!o.duration.empty()) {
    d.duration = option_in_range(spelled("--duration"), o.duration, QuantityKind::time, 0.0, 1e8);
  }
  if (!o.skid.empty()) {
    d.skid_difference = option_quantity(spelled("--skid"), o.skid, QuantityKind::speed);
  }
  d.dt = option_in_range(spelled("--dt"), o.dt, QuantityKind::time, 0.0, 10.0);
  EvaluationInputs evaluation = o.evaluation;
  if (evaluation.equilibrium == "optimal") {
    // The traction policy: the least power at each step, within the equilibria's answers.
    d.optimal_traction = true;
    evaluation.equilibrium = "local";
  }
  apply_evaluation_inputs(evaluation, v, d.performance);
  d.tabulate_wong_reece = !o.exact_wheels;
  return d;
}

// The drive's --equilibrium has a third word, the traction policy `optimal`.
Fields with_optimal_traction(Fields f) {
  for (Field& field : f) {
    if (field.name != "equilibrium") continue;
    field.choices.push_back("optimal");
    field.help =
        "common (one slip for every driven element), local (each driven element balances the "
        "resistance on it, as in RPAT; where one cannot alone, all push at one slip) or optimal "
        "(at each step the slips that need the least power for the balance within the motors, "
        "never more than local or common)";
  }
  return f;
}

}  // namespace

StepSelection step_selection(const std::string& text) {
  const auto bad = [&](const std::string& detail) {
    return InputError(spelled("--steps") +
                      ": expected all, none, every:N (a whole number N >= 1) or every:DISTANCE (a "
                      "length with its unit, such as every:1 m)" +
                      detail + ", got \"" + one_line(text) + "\"");
  };
  StepSelection s;
  s.text = text;
  if (text == "all") return s;
  if (text == "none") {
    s.kind = StepSelection::Kind::none;
    return s;
  }
  if (!text.starts_with("every:")) throw bad("");
  std::string value = text.substr(6);
  while (!value.empty() && value.front() == ' ')
    value.erase(value.begin());
  while (!value.empty() && value.back() == ' ')
    value.pop_back();
  if (value.empty()) throw bad("");
  if (value.find_first_not_of("0123456789") == std::string::npos) {
    std::size_t n = 0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (ec != std::errc{} || ptr != value.data() + value.size() || n < 1) {
      throw bad(": N must be at least 1");
    }
    s.kind = StepSelection::Kind::every_count;
    s.count = n;
    return s;
  }
  double d = 0.0;
  try {
    d = parse_quantity(value, QuantityKind::length, BareNumber::rejected);
  } catch (const InputError&) {
    throw bad("");
  }
  if (!(std::isfinite(d) && d > 0.0)) throw bad(": DISTANCE must be above 0");
  s.kind = StepSelection::Kind::every_distance;
  s.distance = d;
  return s;
}

Fields fields(DriveInputs& o) {
  return vehicle_on_terrain_fields(o.vehicle, o.vehicle_dir, o.terrain) +
         fields(o.soil, "A soil map of the DEM's grid") +
         Fields{{.name = "start",
                 .target = &o.start,
                 .help = "Start X,Y in map coordinates (bare: m); required but with --route"},
                {.name = "heading",
                 .kind = FieldKind::quantity,
                 .target = &o.heading,
                 .help = "Heading, counter-clockwise from +x (bare: deg)",
                 .quantity = QuantityKind::angle,
                 .shown_default = "0; with --route towards its point a lookahead away"},
                {.name = "distance",
                 .kind = FieldKind::quantity,
                 .target = &o.distance,
                 .help = "Stop after this path length (bare: m)",
                 .quantity = QuantityKind::length},
                {.name = "duration",
                 .kind = FieldKind::quantity,
                 .target = &o.duration,
                 .help = "Stop after this simulated time (bare: s)",
                 .quantity = QuantityKind::time},
                {.name = "waypoints",
                 .kind = FieldKind::path,
                 .target = &o.waypoints,
                 .help = "Follow these points (CSV: x [m],y [m]) by skid steering, stop at the "
                         "last"},
                {.name = "route",
                 .kind = FieldKind::path,
                 .target = &o.route,
                 .help = "Follow a planned route (the JSON or GeoJSON of terramech route) from "
                         "its first point; the summary gives its planned energy beside the "
                         "driven"},
                {.name = "lookahead",
                 .kind = FieldKind::quantity,
                 .target = &o.lookahead,
                 .help = "With --route: pure pursuit of the route's point this far ahead (bare: m)",
                 .quantity = QuantityKind::length,
                 .shown_default = "1 m"},
                {.name = "skid",
                 .kind = FieldKind::quantity,
                 .target = &o.skid,
                 .help = "Skid steering: right minus left wheel ground speed (bare: m/s)",
                 .quantity = QuantityKind::speed},
                {.name = "dt",
                 .kind = FieldKind::quantity,
                 .target = &o.dt,
                 .help = "Time step (bare: s)",
                 .quantity = QuantityKind::time,
                 .shown_default = "0.1 s"}} +
         with_optimal_traction(fields(o.evaluation)) +
         Fields{{.name = "exact_wheels",
                 .kind = FieldKind::flag,
                 .target = &o.exact_wheels,
                 .help = "Wong-Reece: the stress integrals at every step instead of the table"},
                {.name = "passes_in",
                 .kind = FieldKind::path,
                 .target = &o.passes_in,
                 .help = "Pass map of earlier traverses (a raster of whole counts on the DEM's "
                         "grid)"},
                {.name = "steps",
                 .target = &o.steps,
                 .help = "The steps the documents list: all, none, every:N (steps 0, N, 2N, ... "
                         "and the last) or every:DISTANCE (the first, one each time the distance "
                         "travelled passes the next multiple of DISTANCE, such as every:1 m, and "
                         "the last); the simulation and the summary are the same",
                 .shown_default = "all"}};
}

DriveRun drive(DriveInputs o) {
  check(fields(o));
  if (!o.dem) note_input(o.terrain);
  if (!o.waypoints.empty()) note_input(o.waypoints);
  if (!o.route.empty() && !o.route_plan) note_input(o.route);
  if (!o.passes_in.empty()) note_input(o.passes_in);
  DriveRun run;
  run.steps = step_selection(o.steps);
  run.terrain = o.terrain;
  run.vehicle = find_vehicle(o.vehicle, o.vehicle_dir);
  std::optional<RoutePlan> plan;
  if (o.route_plan) {
    if (o.route.empty()) o.route = "route";  // the plan given counts as the one stop
    plan = std::move(o.route_plan);
  } else if (!o.route.empty()) {
    plan = read_route_plan(o.route);
  }
  run.options = drive_options(o, run.vehicle, plan ? &*plan : nullptr);
  run.options.on_step = o.on_step;
  run.dem = o.dem ? std::move(*o.dem) : read_dem(o.terrain);
  if (!o.passes_in.empty()) run.options.prior_passes = read_passes(o.passes_in, run.dem.geometry);
  SoilsOnGrid on = soils_on(o.soil, run.dem.geometry, "drive");
  run.map = std::move(on.map);
  run.result = simulate_drive(run.vehicle, run.dem, run.map, on.soils, run.options);
  if (plan) {
    // The plan's energy compares with the drive's only for the same vehicle and settings.
    if (!plan->vehicle.empty() && plan->vehicle != run.vehicle.id) {
      run.result.warnings.push_back("the route was planned for " + plan->vehicle + ", not " +
                                    run.vehicle.id + ": its planned energy is another vehicle's");
    }
    if (!plan->evaluation.is_null() &&
        plan->evaluation != evaluation_json(run.vehicle, run.options.performance)) {
      run.result.warnings.push_back(
          "the route was planned with other evaluation settings than the drive's (its "
          "summary's evaluation): the planned energy is not the same question");
    }
  }
  return run;
}

void write_drive_document(const DriveRun& run, const std::string& format,
                          const std::function<void(std::string_view)>& sink) {
  if (format == "json") {
    write_drive_json(run.result, run.vehicle, run.options, run.map, run.steps, sink);
    return;
  }
  sink(rendered(drive_document(run, format)));
}

Document drive_document(const DriveRun& run, const std::string& format) {
  const DriveResult& r = run.result;
  if (format == "json")
    return document_in(format, drive_json(r, run.vehicle, run.options, run.map, run.steps), {});
  return document_in(
      format, {},
      format == "csv"
          ? csv_context({"terramech drive: " + run.vehicle.id + " on " + run.terrain,
                         "evaluation: " + evaluation_line(run.vehicle, run.options.performance),
                         std::string("status: ") + drive_status_name(r.status) + ": " + r.reason,
                         "steps: " + std::to_string(r.steps.size()) + " simulated, " +
                             std::to_string(written_steps(r, run.steps).size()) + " written (" +
                             run.steps.text + ")"}) +
                drive_csv(r, run.vehicle, run.steps)
      : format == "html" ? drive_page(r, run.vehicle, run.dem, run.map, run.options, run.terrain,
                                      model_word(run.options.performance.model), run.steps)
                         : drive_text(r, run.vehicle, run.options, run.terrain));
}

}  // namespace terramech::app
