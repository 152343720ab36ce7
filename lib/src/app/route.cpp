// `terramech route`: the least-cost route of a vehicle over a DEM.

#include "terramech/app/route.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "terramech/app/face.hpp"
#include "terramech/app/run_files.hpp"
#include "terramech/error.hpp"
#include "terramech/performance/terrainability.hpp"
#include "terramech/terrain/feature_csv.hpp"
#include "terramech/terrain/raster_io.hpp"
#include "terramech/traverse/drive.hpp"

namespace terramech::app {
namespace {

// "X,Y" in metres (units allowed on each) of option `option`.
std::array<double, 2> parse_route_point(const std::string& option, const std::string& text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
    throw InputError(spelled(option) +
                     ": expected X,Y in map coordinates (\"12.5,30\" or \"12.5 m,30 m\"), got \"" +
                     text + "\"");
  }
  return {option_quantity(spelled(option), text.substr(0, comma), QuantityKind::length),
          option_quantity(spelled(option), text.substr(comma + 1), QuantityKind::length)};
}

RouteCost parse_cost(const std::string& word) {
  if (word == "time") return RouteCost::time;
  if (word == "distance") return RouteCost::distance;
  return RouteCost::energy;
}

// Half the vehicle's width [m], by which rocks are dilated: the overall width, else the track
// width plus a wheel's width, else 0.
double half_width(const Vehicle& v) {
  if (v.geometry.width) return 0.5 * *v.geometry.width;
  if (v.geometry.track_width) {
    return 0.5 * (*v.geometry.track_width + (v.wheels ? v.wheels->width : 0.0));
  }
  return 0.0;
}

// How far the wheels reach from the body reference at any heading [m]: the farthest wheel
// centre plus half a wheel diameter; half the width when the wheels cannot be placed.
double wheel_reach(const Vehicle& v) {
  try {
    double track = 0.0;
    bool assumed = false;
    double reach = 0.0;
    for (const auto& p : wheel_positions(v, track, assumed))
      reach = std::max(reach, std::hypot(p[0], p[1]));
    return reach + (v.wheels ? 0.5 * v.wheels->diameter : 0.0);
  } catch (const InputError&) {
    return half_width(v);
  }
}

}  // namespace

Fields fields(RouteInputs& o) {
  return vehicle_on_terrain_fields(o.vehicle, o.vehicle_dir, o.terrain) +
         fields(o.soil, "A soil map of the DEM's grid") +
         Fields{{.name = "from",
                 .target = &o.from,
                 .help = "Start X,Y in map coordinates (bare: m)",
                 .required = true},
                {.name = "to",
                 .target = &o.to,
                 .help = "Goal X,Y in map coordinates (bare: m)",
                 .required = true},
                {.name = "via",
                 .target = &o.via,
                 .help = "Pass through X,Y on the way (repeat for several, in order)"},
                {.name = "cost",
                 .target = &o.cost,
                 .help = "What the route minimises",
                 .choices = {"energy", "time", "distance"},
                 .shown_default = "energy"},
                {.name = "rocks_csv",
                 .kind = FieldKind::path,
                 .target = &o.rocks_csv,
                 .help = "Rocks taller than the negotiable height are no-go (x, y, diameter, "
                         "height)"},
                {.name = "heading_at_goal",
                 .kind = FieldKind::quantity,
                 .target = &o.heading_at_goal,
                 .help = "Arrive along this heading, counter-clockwise from +x (bare: deg), to "
                         "within half the widest gap between the moves' headings (13.3 deg on "
                         "square cells)",
                 .quantity = QuantityKind::angle},
                {.name = "snap",
                 .kind = FieldKind::quantity,
                 .target = &o.snap,
                 .help = "Move a start, via or goal that lies in a no-go cell to the nearest go "
                         "cell within this distance (bare: m)",
                 .quantity = QuantityKind::length,
                 .shown_default = "0: never"}} +
         fields(o.evaluation);
}

RouteRun route(RouteInputs o) {
  check(fields(o));
  if (!o.dem) note_input(o.terrain);
  if (!o.rocks_csv.empty()) note_input(o.rocks_csv);
  std::vector<std::array<double, 2>> points{parse_route_point("--from", o.from)};
  for (const std::string& v : o.via)
    points.push_back(parse_route_point("--via", v));
  points.push_back(parse_route_point("--to", o.to));
  RouteRun run;
  run.dem = o.dem ? std::move(*o.dem) : read_dem(o.terrain);
  const HeightGrid& dem = run.dem;
  run.vehicle = find_vehicle(o.vehicle, o.vehicle_dir);
  CostTableOptions table_options;
  apply_evaluation_inputs(o.evaluation, run.vehicle, table_options.performance);
  const SoilsOnGrid on = soils_on(o.soil, dem.geometry, "route");
  std::vector<Rock> rocks;
  if (o.rocks) {
    rocks = std::move(*o.rocks);
  } else if (!o.rocks_csv.empty()) {
    rocks = read_rocks_csv(o.rocks_csv).rocks;
  }
  const std::optional<double> max_rock = max_negotiable_rock_height(run.vehicle);
  if (!rocks.empty() && !max_rock) {
    throw InputError(spelled("--rocks-csv") + ": the vehicle " + run.vehicle.id +
                     " has neither wheels nor a ground clearance, so no negotiable rock height");
  }
  std::vector<CostTable> tables;
  for (const Soil& s : on.soils)
    tables.push_back(cost_table(run.vehicle, s, table_options));
  run.map = route_map(dem, on.map, std::move(tables), rocks, max_rock, half_width(run.vehicle),
                      wheel_reach(run.vehicle));
  RouteOptions route_options{parse_cost(o.cost), 16, std::nullopt};
  if (!o.heading_at_goal.empty()) {
    route_options.heading_at_goal =
        option_quantity(spelled("--heading-at-goal"), o.heading_at_goal, QuantityKind::angle);
  }
  if (!o.snap.empty()) {
    route_options.snap = option_in_range(spelled("--snap"), o.snap, QuantityKind::length, 0.0, 1e4);
  }
  run.result = plan_route(dem, run.map, points, route_options);
  run.context = {run.vehicle, o.terrain, table_options.performance};
  return run;
}

Document route_document(const RouteRun& run, const std::string& format) {
  if (format == "json") return {format, route_json(run.result, run.map, run.context), {}};
  if (format == "geojson") {
    return {format, {}, json::dump(route_geojson(run.result, run.map, run.context))};
  }
  if (format == "csv") return {format, {}, route_csv(run.result, run.map, run.context)};
  if (format == "html") {
    return {format, {}, route_page(run.result, run.map, run.context, run.dem)};
  }
  return {format, {}, route_text(run.result, run.map, run.context)};
}

}  // namespace terramech::app
