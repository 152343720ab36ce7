#include "terramech/route/route_document.hpp"

#include <cctype>
#include <cmath>
#include <numbers>
#include <sstream>

#include "terramech/error.hpp"
#include "terramech/io/csv_context.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/html_page.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/message.hpp"
#include "terramech/io/scene_view.hpp"
#include "terramech/io/svg_plot.hpp"
#include "terramech/io/text_table.hpp"
#include "terramech/performance/evaluation_document.hpp"
#include "terramech/terrain/scene_terrain.hpp"
#include "terramech/traverse/drive.hpp"

namespace terramech {
namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;

const char* status_word(RouteStatus s) {
  return s == RouteStatus::found ? "found" : "no_route";
}

const char* cost_unit(RouteCost c) {
  return c == RouteCost::energy ? "J" : c == RouteCost::time ? "s" : "m";
}

json::Value summary_json(const RouteResult& r, const RouteContext& c) {
  json::Value s = json::object(16);
  s["status"] = status_word(r.status);
  s["length"] = r.length;
  s["energy"] = r.energy;
  s["time"] = r.time;
  s["max_pitch"] = r.max_pitch;
  s["max_roll"] = r.max_roll;
  s["expanded"] = r.expanded;
  s["wall_time"] = r.wall_time;
  s["cost"] = route_cost_name(r.cost);
  s["total_cost"] = r.total_cost;
  s["reason"] = r.status == RouteStatus::found ? json::Value(nullptr) : json::Value(r.reason);
  json::Value moved = json::Value::array();
  for (const auto& [which, to] : r.moved) {
    json::Value m;
    m["point"] = which;
    m["to"] = json::Value::array({to[0], to[1]});
    moved.push_back(std::move(m));
  }
  s["moved"] = std::move(moved);
  s["blocked_by"] =
      r.blocked_by ? json::Value(std::string(no_go_word(*r.blocked_by))) : json::Value(nullptr);
  s["nearest"] =
      r.nearest ? json::Value(json::Array{(*r.nearest)[0], (*r.nearest)[1]}) : json::Value(nullptr);
  s["heading_at_goal"] = r.heading_at_goal ? json::Value(*r.heading_at_goal) : json::Value(nullptr);
  s["heading_tolerance"] =
      r.heading_at_goal ? json::Value(r.heading_tolerance) : json::Value(nullptr);
  s["vehicle"] = c.vehicle.id;
  s["terrain"] = c.terrain;
  s["evaluation"] = evaluation_json(c.vehicle, c.performance);
  return s;
}

}  // namespace

json::Value route_json(const RouteResult& r, const RouteMap& map, const RouteContext& c) {
  json::Value out = json::object(2);
  out["summary"] = summary_json(r, c);
  json::Value path = json::Array{};
  for (const RoutePoint& p : r.path) {
    json::Value v = json::object(8);
    v["x"] = p.x;
    v["y"] = p.y;
    v["z"] = p.z;
    v["heading"] = p.heading;
    v["pitch"] = p.pitch;
    v["roll"] = p.roll;
    v["soil"] = map.tables[p.soil].soil;
    v["cost"] = p.cost;
    path.push_back(std::move(v));
  }
  out["path"] = std::move(path);
  json::require_finite(out);
  return out;
}

std::string route_text(const RouteResult& r, const RouteMap& map, const RouteContext& c) {
  std::string out = "Route of " + c.vehicle.id + " on " + c.terrain + ", least " +
                    route_cost_name(r.cost) + "\n" + evaluation_line(c.vehicle, c.performance) +
                    "\n";
  if (r.status != RouteStatus::found) {
    out += "No route: " + r.reason + "\n";
    out += "Expanded " + std::to_string(r.expanded) + " cells in " + format_number(r.wall_time) +
           " s\n";
    return out;
  }
  out += "Length " + format_number(r.length) + " m, energy " + format_number(r.energy) +
         " J, time " + format_number(r.time) + " s; largest pitch " +
         format_number(r.max_pitch * kToDeg) + " deg, largest roll " +
         format_number(r.max_roll * kToDeg) + " deg\n";
  for (const auto& [which, to] : r.moved) {
    std::string w = which;
    w[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(w[0])));
    out += w;
    out += " lay in a no-go cell: moved to (" + format_number(to[0]) + ", " + format_number(to[1]) +
           ")\n";
  }
  if (r.heading_at_goal && !r.path.empty()) {
    out += "Arrives heading " + format_number(r.path.back().heading * kToDeg) + " deg (asked " +
           format_number(*r.heading_at_goal * kToDeg) + " deg, the moves allow within " +
           format_number(r.heading_tolerance * kToDeg, 3) + " deg)\n";
  }
  out += "Expanded " + std::to_string(r.expanded) + " cells in " + format_number(r.wall_time) +
         " s; " + std::to_string(r.path.size()) + " points\n\n";
  TextTable t;
  t.header = {
      "x [m]",       "y [m]",      "z [m]", "heading [deg]",
      "pitch [deg]", "roll [deg]", "soil",  std::string("cost [") + cost_unit(r.cost) + "]"};
  t.numeric = {true, true, true, true, true, true, false, true};
  for (const RoutePoint& p : r.path) {
    t.rows.push_back({format_number(p.x), format_number(p.y), format_number(p.z),
                      format_number(p.heading * kToDeg), format_number(p.pitch * kToDeg),
                      format_number(p.roll * kToDeg), map.tables[p.soil].soil,
                      format_number(p.cost)});
  }
  out += render_text_table(t);
  return out;
}

std::string route_csv(const RouteResult& r, const RouteMap& map, const RouteContext& c) {
  std::vector<std::string> context{
      "route of " + c.vehicle.id + " on " + c.terrain + ", least " + route_cost_name(r.cost),
      evaluation_line(c.vehicle, c.performance),
      std::string("status ") + status_word(r.status) +
          (r.status == RouteStatus::found ? "" : ": " + r.reason)};
  if (r.status == RouteStatus::found) {
    context.push_back("length " + round_trip_number(r.length) + " m, energy " +
                      round_trip_number(r.energy) + " J, time " + round_trip_number(r.time) + " s");
  }
  std::string out = csv_context(context);
  out += std::string("x_m,y_m,z_m,heading_deg,pitch_deg,roll_deg,soil,cost_") + cost_unit(r.cost) +
         "\n";
  for (const RoutePoint& p : r.path) {
    for (const double v : {p.x, p.y, p.z, p.heading * kToDeg, p.pitch * kToDeg, p.roll * kToDeg}) {
      out += round_trip_number(v);
      out += ',';
    }
    out += map.tables[p.soil].soil + "," + round_trip_number(p.cost) + "\n";
  }
  return out;
}

json::Value route_geojson(const RouteResult& r, const RouteMap& map, const RouteContext& c) {
  json::Value coordinates = json::Array{};
  for (const RoutePoint& p : r.path)
    coordinates.push_back(json::Array{p.x, p.y, p.z});
  json::Value geometry = json::object(2);
  geometry["type"] = "LineString";
  geometry["coordinates"] = std::move(coordinates);
  json::Value feature = json::object(3);
  feature["type"] = "Feature";
  feature["geometry"] = std::move(geometry);
  feature["properties"] = summary_json(r, c);
  json::Value out = json::object(3);
  out["type"] = "FeatureCollection";
  // The DEM's CRS by its authority code, as the 2008 GeoJSON specification names one (RFC 7946
  // dropped the member; GDAL and QGIS still read it).
  if (const std::string& code = map.geometry.crs.code; !code.empty()) {
    const std::size_t colon = code.find(':');
    json::Value properties = json::object(1);
    properties["name"] = "urn:ogc:def:crs:" + code.substr(0, colon) + "::" + code.substr(colon + 1);
    json::Value crs = json::object(2);
    crs["type"] = "name";
    crs["properties"] = std::move(properties);
    out["crs"] = std::move(crs);
  }
  out["features"] = json::Array{std::move(feature)};
  json::require_finite(out);
  return out;
}

namespace {

// The finite number at `key` of `object`, or an InputError naming `where` and the key.
double route_number(const json::Value& object, const std::string& key, const std::string& where) {
  const auto it = object.is_object() ? object.find(key) : object.end();
  if (it == object.end() || !it->is_number() || !std::isfinite(it->get<double>())) {
    throw InputError(
        where + key + ": must be a finite number" +
        (it == object.end() ? std::string(", missing") : ", got " + one_line(it->dump())));
  }
  return it->get<double>();
}

// The member `key` of `object`, which must be of the kind `is` checks.
const json::Value& route_member(const json::Value& object, const std::string& key,
                                const std::string& where, bool (json::Value::*is)() const noexcept,
                                const char* kind) {
  const auto it = object.is_object() ? object.find(key) : object.end();
  if (it == object.end() || !((*it).*is)()) {
    std::string got = ", missing";
    if (!object.is_object()) {
      got = ", but the document holding it is a " + std::string(object.type_name());
    } else if (it != object.end()) {
      got = ", got a " + std::string(it->type_name());
    }
    throw InputError(where + key + ": must be " + kind + got);
  }
  return *it;
}

}  // namespace

RoutePlan read_route_plan(const std::filesystem::path& path) {
  const std::string origin = one_line(path.string());
  json::Value doc;
  try {
    doc = json::Value::parse(read_input_file(path));
  } catch (const json::Value::parse_error& e) {
    throw InputError(origin + ": not JSON (" + one_line(e.what()) +
                     "); give the JSON or GeoJSON of terramech route");
  }
  const std::string where = origin + ": ";
  RoutePlan plan;
  const json::Value* summary = nullptr;
  const bool geojson = doc.is_object() && doc.contains("type");
  if (geojson) {
    const json::Value& features =
        route_member(doc, "features", where, &json::Value::is_array, "an array of one Feature");
    if (features.empty()) throw InputError(where + "features: must hold the route's Feature");
    const json::Value& f = features.at(0);
    const json::Value& geometry =
        route_member(f, "geometry", where + "features[0].", &json::Value::is_object, "an object");
    const auto type = geometry.find("type");
    if (type == geometry.end() || !type->is_string() || type->get<std::string>() != "LineString") {
      throw InputError(where + "features[0].geometry.type: must be \"LineString\"");
    }
    const json::Value& coordinates =
        route_member(geometry, "coordinates", where + "features[0].geometry.",
                     &json::Value::is_array, "an array of positions");
    for (std::size_t k = 0; k < coordinates.size(); ++k) {
      const json::Value& c = coordinates[k];
      const std::string at = where + "features[0].geometry.coordinates[" + std::to_string(k) + "]";
      if (!c.is_array() || c.size() < 2 || !c[0].is_number() || !c[1].is_number() ||
          !std::isfinite(c[0].get<double>()) || !std::isfinite(c[1].get<double>())) {
        throw InputError(at + ": must be a position [x, y] or [x, y, z] of finite numbers");
      }
      plan.points.push_back({c[0].get<double>(), c[1].get<double>()});
    }
    summary = &route_member(f, "properties", where + "features[0].", &json::Value::is_object,
                            "an object (the route's summary)");
  } else {
    summary = &route_member(doc, "summary", where, &json::Value::is_object, "an object");
    const json::Value& points =
        route_member(doc, "path", where, &json::Value::is_array, "an array of points");
    for (std::size_t k = 0; k < points.size(); ++k) {
      const std::string at = where + "path[" + std::to_string(k) + "].";
      plan.points.push_back({route_number(points[k], "x", at), route_number(points[k], "y", at)});
    }
  }
  const std::string in_summary = where + (geojson ? "features[0].properties." : "summary.");
  const std::string status =
      route_member(*summary, "status", in_summary, &json::Value::is_string, "a string")
          .get<std::string>();
  if (status != "found") {
    throw InputError(in_summary + "status: must be \"found\" to drive the route, got \"" +
                     one_line(status) + "\"");
  }
  plan.energy = route_number(*summary, "energy", in_summary);
  if (const auto v = summary->find("vehicle"); v != summary->end() && v->is_string()) {
    plan.vehicle = v->get<std::string>();
  }
  if (const auto e = summary->find("evaluation"); e != summary->end() && e->is_object()) {
    plan.evaluation = *e;
  }
  if (plan.points.size() < 2) {
    throw InputError(where + "a route needs at least two points, got " +
                     std::to_string(plan.points.size()));
  }
  return plan;
}

// The page: its summary and a 3-D view of the plan.
std::string route_page(const RouteResult& r, const RouteMap& map, const RouteContext& c,
                       const HeightGrid& dem) {
  const GridGeometry& g = dem.geometry;
  std::ostringstream o;
  const std::string title = "terramech route: " + c.vehicle.id;
  o << io::html_page_start(title) << "<h1>" << io::escape_html(title) << "</h1>\n<pre class=\""
    << "summary\">" << io::escape_html(route_text(r, map, c)) << "</pre>\n";
  io::Scene s;
  SoilMap soils{map.geometry, {}, {}};
  soils.cells.reserve(map.cells.size());
  for (const RouteCell& cell : map.cells)
    soils.cells.push_back(cell.soil);
  for (const CostTable& t : map.tables)
    soils.soils.push_back(t.soil);
  s.terrain = scene_terrain(dem, &soils);
  const double x0 = g.x_min, y0 = g.y_min();
  io::SceneQuantity cost{"cost so far", cost_unit(r.cost), {}}, pitch{"pitch", "deg", {}},
      roll{"roll", "deg", {}};
  const double radius = c.vehicle.wheels ? 0.5 * c.vehicle.wheels->diameter : 0.0;
  double along = 0.0;
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    const RoutePoint& p = r.path[i];
    if (i > 0) {
      const RoutePoint& q = r.path[i - 1];
      along += std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) +
                         (p.z - q.z) * (p.z - q.z));
    }
    // The vehicle's reference point at its axles' height above the path, as the traverse has it.
    s.poses.push_back({along / c.performance.speed, p.x - x0, p.y - y0, p.z + radius, p.roll,
                       p.pitch, p.heading});
    cost.values.push_back(p.cost);
    pitch.values.push_back(p.pitch * kToDeg);
    roll.values.push_back(p.roll * kToDeg);
  }
  s.quantities = {std::move(cost), std::move(pitch), std::move(roll)};
  if (c.vehicle.wheels && !r.path.empty()) {
    double track = 0.0;
    bool assumed = false;
    io::SceneRover rover;
    try {
      rover.wheels = wheel_positions(c.vehicle, track, assumed);
    } catch (const InputError&) {
      rover.wheels.clear();  // a vehicle without the geometry: its body alone
    }
    rover.wheel_radius = radius;
    rover.wheel_width = c.vehicle.wheels->width;
    const double wheelbase = c.vehicle.geometry.wheelbase.value_or(c.vehicle.wheels->diameter);
    rover.length = c.vehicle.geometry.length.value_or(wheelbase + c.vehicle.wheels->diameter);
    rover.width = c.vehicle.geometry.width.value_or(track + c.vehicle.wheels->width);
    rover.height = std::max(0.1, 0.25 * rover.width);
    rover.clearance = c.vehicle.geometry.ground_clearance
                          ? *c.vehicle.geometry.ground_clearance - radius
                          : 0.5 * radius;
    s.rover = std::move(rover);
  }
  s.caption = r.status == RouteStatus::found
                  ? "The planned path and " + c.vehicle.id + " posed at each of its " +
                        std::to_string(r.path.size()) + " points, over the site coloured by soil."
                  : "No route: " + r.reason + ".";
  o << io::scene_view_html(s) << io::html_page_end();
  return o.str();
}

}  // namespace terramech
