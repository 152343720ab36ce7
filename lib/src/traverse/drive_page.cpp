#include "terramech/traverse/drive_page.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>
#include <string_view>

#include "terramech/io/base64.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/html_page.hpp"
#include "terramech/io/svg_plot.hpp"
#include "terramech/performance/evaluation_document.hpp"
#include "terramech/terrain/hillshade.hpp"
#include "terramech/terrain/raster_io.hpp"
#include "terramech/terrain/scene_terrain.hpp"
#include "terramech/traverse/wheel_placement.hpp"
#include "terramech/units/angle.hpp"

namespace terramech {
namespace {

constexpr std::size_t kImageSide = 1024;

io::PlotSpec time_plot(const std::vector<DriveStep>& steps, const std::string& title,
                       const std::string& y_label, const std::vector<std::string>& names,
                       double (*value)(const DriveStep&, std::size_t)) {
  io::PlotSpec p;
  p.title = title;
  p.x_label = "time [s]";
  p.y_label = y_label;
  p.empty_note = "no data: the drive has no steps";
  p.legend = names.size() > 1;  // one series: the title names it
  for (std::size_t k = 0; k < names.size(); ++k) {
    io::PlotSeries s;
    s.name = names[k];
    for (const DriveStep& st : steps)
      s.points.push_back({st.t, value(st, k), true});
    p.series.push_back(std::move(s));
  }
  return p;
}

// Wheel k of the traverse's wheels (the report's order: rut by rut from the left, front axle
// first, docs/traverse.md) as its axle and rut, both from 0.
std::pair<int, int> axle_and_rut(const Vehicle& v, std::size_t k) {
  const int per_rut = v.wheels && v.wheels->per_rut > 0 ? v.wheels->per_rut : 1;
  const int i = static_cast<int>(k);
  return {i % per_rut, i / per_rut};
}

std::string wheel_label(const Vehicle& v, std::size_t k) {
  const auto [axle, rut] = axle_and_rut(v, k);
  return element_label(ElementKind::wheel, axle, rut);
}

// "wheel axle 1 rut 1 12.3, wheel axle 2 rut 1 11.9" (a figure per wheel, labelled).
std::string per_wheel(const Vehicle& v, const std::vector<double>& values) {
  std::string out;
  for (std::size_t k = 0; k < values.size(); ++k)
    out += (k ? ", " : "") + wheel_label(v, k) + " " + format_number(values[k]);
  return out;
}

json::Value drive_summary_json(const DriveResult& r, const Vehicle& v, const DriveOptions& d) {
  json::Array torques;
  for (const double t : r.max_torque)
    torques.emplace_back(t);
  json::Array warnings;
  for (const auto& w : r.warnings)
    warnings.emplace_back(w);
  return json::Object{
      {"vehicle", v.id},
      {"model", wheel_model_name(d.performance.model)},
      {"evaluation", evaluation_json(v, d.performance)},
      {"traction", d.optimal_traction ? "optimal" : equilibrium_name(d.performance.equilibrium)},
      {"status", std::string(drive_status_name(r.status))},
      {"reason", r.reason},
      {"stopped_at", r.stop ? json::Value(json::Object{{"x", r.stop->x},
                                                       {"y", r.stop->y},
                                                       {"t", r.stop->t},
                                                       {"distance", r.stop->distance},
                                                       {"pitch", r.stop->pitch},
                                                       {"roll", r.stop->roll},
                                                       {"soil", r.stop->soil},
                                                       {"wheel", r.stop->wheel},
                                                       {"against", r.stop->against}})
                            : json::Value(nullptr)},
      {"distance", r.distance},
      {"horizontal_distance", r.horizontal_distance},
      {"duration", r.duration},
      {"energy", r.energy},
      {"planned_energy", d.planned_energy ? json::Value(*d.planned_energy) : json::Value(nullptr)},
      {"mean_power", r.mean_power},
      {"max_torque", std::move(torques)},
      {"mean_slip", r.mean_slip},
      {"common_steps", r.common_steps},
      {"steps", r.steps.size()},
      {"track_width", r.track_width},
      {"track_width_assumed", r.track_width_assumed},
      {"wall_time", r.wall_time},
      {"warnings", std::move(warnings)}};
}

}  // namespace

namespace {

// The scene through `steps` (drive_scene's).
io::Scene scene_of(const std::vector<DriveStep>& steps, const Vehicle& v, const HeightGrid& dem,
                   const SoilMap& soils) {
  const GridGeometry& g = dem.geometry;
  io::Scene s;
  s.terrain = scene_terrain(dem, &soils);
  const double x0 = g.x_min, y0 = g.y_min();
  const std::size_t n = steps.size();
  const std::size_t keep = std::min(n, io::kScenePoses);
  std::vector<std::size_t> picked;
  for (std::size_t i = 0; i < keep; ++i)
    picked.push_back(keep == 1 ? n - 1 : i * (n - 1) / (keep - 1));
  const std::size_t wheels = n == 0 ? 0 : steps.front().wheels.size();
  s.tracks.assign(wheels, {});
  io::SceneQuantity power{"electrical power", "W", {}}, slip{"largest slip", "-", {}},
      sinkage{"largest sinkage", "m", {}}, pitch{"pitch", "deg", {}};
  for (const std::size_t i : picked) {
    const DriveStep& st = steps[i];
    s.poses.push_back({st.t, st.x - x0, st.y - y0, st.z, st.roll, st.pitch, st.yaw});
    double deepest = 0.0;
    for (std::size_t k = 0; k < wheels; ++k) {
      const DriveWheel& w = st.wheels[k];
      bool inside = true;
      const double z = terrain_height(dem, w.x, w.y, inside);
      s.tracks[k].push_back({w.x - x0, w.y - y0, std::isnan(z) ? st.z : z});
      deepest = std::max(deepest, w.sinkage);
    }
    power.values.push_back(st.power);
    slip.values.push_back(st.slip);
    sinkage.values.push_back(deepest);
    pitch.values.push_back(st.pitch * 180.0 / std::numbers::pi);
  }
  s.quantities = {std::move(power), std::move(slip), std::move(sinkage), std::move(pitch)};
  if (v.wheels) {
    double track = 0.0;
    bool assumed = false;
    io::SceneRover rover;
    rover.wheels = wheel_positions(v, track, assumed);
    rover.wheel_radius = 0.5 * v.wheels->diameter;
    rover.wheel_width = v.wheels->width;
    const double wheelbase = v.geometry.wheelbase.value_or(0.0);
    rover.length = v.geometry.length.value_or(wheelbase + v.wheels->diameter);
    rover.width = v.geometry.width.value_or(track + v.wheels->width);
    rover.height = std::max(0.1, 0.25 * rover.width);
    rover.clearance = v.geometry.ground_clearance
                          ? *v.geometry.ground_clearance - rover.wheel_radius
                          : 0.5 * rover.wheel_radius;
    s.rover = std::move(rover);
  }
  s.caption = "The site (shaded, coloured by soil), the body's path and the wheels' tracks, and " +
              v.id + " at each step (" + std::to_string(keep) + " of " + std::to_string(n) +
              " steps).";
  return s;
}

}  // namespace

io::Scene drive_scene(const DriveResult& r, const Vehicle& v, const HeightGrid& dem,
                      const SoilMap& soils) {
  return scene_of(r.steps, v, dem, soils);
}

std::string drive_page(const DriveResult& r, const Vehicle& v, const HeightGrid& dem,
                       const SoilMap& soils, const DriveOptions& options,
                       const std::string& terrain, const std::string& model,
                       const StepSelection& selection) {
  // The steps drawn: those the selection lists (a copy of them when it thins).
  std::vector<DriveStep> kept;
  if (selection.kind != StepSelection::Kind::all) {
    for (const std::size_t i : written_steps(r, selection))
      kept.push_back(r.steps[i]);
  }
  const std::vector<DriveStep>& steps = selection.kind == StepSelection::Kind::all ? r.steps : kept;
  const std::vector<std::array<double, 2>>& waypoints = options.waypoints;
  const GridGeometry& g = dem.geometry;
  const std::size_t factor = downsample_factor(g, kImageSide);
  const HeightGrid small = downsample(dem, factor);
  const SoilMap small_soils = downsample(soils, factor);
  const std::string png =
      encode_png_rgb(small.geometry.columns, small.geometry.rows, shaded_rgb(small, &small_soils));
  const double w = static_cast<double>(small.geometry.columns);
  const double h = static_cast<double>(small.geometry.rows);
  // Map metres to image pixels: x east, y north (up).
  // The image's pixels are blocks of `factor` cells from the DEM's north-west corner.
  const auto px = [&](double x) { return (x - g.x_min) / small.geometry.cell_x; };
  const auto py = [&](double y) { return (g.y_max - y) / small.geometry.cell_y; };
  // Drawn at least 900 px wide, whatever the DEM's size: the strokes scale with it.
  const double zoom = std::max(1.0, 900.0 / w);
  const double stroke = 1.0 / zoom;

  std::ostringstream o;
  o << io::html_page_start("terramech drive: " + v.id) << "<h1>"
    << io::escape_html("terramech drive: " + v.id) << "</h1>\n"
    << "<p>" << io::escape_html(v.name) << " on " << io::escape_html(terrain) << ", "
    << io::escape_html(model) << " wheels.</p>\n";
  // The warnings under the heading, where they are read.
  for (const auto& warning : r.warnings) {
    o << "<p class=\"warning\">warning: " << io::escape_html(warning) << "</p>\n";
  }
  o << "<table class=\"summary\">\n";
  const auto row = [&](const std::string& key, const std::string& value) {
    o << "<tr data-quantity=\"" << key << "\"><th>" << io::escape_html(key) << "</th><td>"
      << io::escape_html(value) << "</td></tr>\n";
  };
  row("status", std::string(drive_status_name(r.status)) + ": " + r.reason);
  row("distance", format_number(r.distance) + " m along the ground, " +
                      format_number(r.horizontal_distance) + " m in plan");
  row("duration", format_number(r.duration) + " s");
  row("energy", format_number(r.energy) + " J");
  row("mean_power", format_number(r.mean_power) + " W");
  row("mean_slip", format_number(r.mean_slip, 3));
  row("max_torque", per_wheel(v, r.max_torque) + " N m");
  o << "</table>\n<p class=\"steps\">" << r.steps.size() << " steps simulated, " << steps.size()
    << " drawn (steps " << io::escape_html(selection.text) << ").</p>\n";

  o << "<h2>Path</h2>\n<svg class=\"map\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << w
    << " " << h << "\" width=\"" << w * zoom << "\" height=\"" << h * zoom << "\">\n"
    << "<image width=\"" << w << "\" height=\"" << h << "\" href=\"data:image/png;base64,"
    << io::base64(png) << "\"/>\n";
  const std::size_t wheels = steps.empty() ? 0 : steps.front().wheels.size();
  for (std::size_t k = 0; k < wheels; ++k) {
    o << "<polyline class=\"wheel\" fill=\"none\" stroke=\"#e69f00\" stroke-width=\"" << stroke
      << "\" points=\"";
    for (const DriveStep& st : steps)
      o << px(st.wheels[k].x) << "," << py(st.wheels[k].y) << " ";
    o << "\"/>\n";
  }
  o << "<polyline class=\"path\" fill=\"none\" stroke=\"#0072b2\" stroke-width=\"" << 2 * stroke
    << "\" points=\"";
  for (const DriveStep& st : steps)
    o << px(st.x) << "," << py(st.y) << " ";
  o << "\"/>\n";
  if (options.lookahead && !waypoints.empty()) {
    // A planned route: its points as one dashed line.
    o << "<polyline class=\"planned\" fill=\"none\" stroke=\"white\" stroke-width=\""
      << 1.5 * stroke << "\" stroke-dasharray=\"" << 6 * stroke << " " << 4 * stroke
      << "\" points=\"";
    for (const auto& p : waypoints)
      o << px(p[0]) << "," << py(p[1]) << " ";
    o << "\"><title>planned route</title></polyline>\n";
  }
  for (std::size_t k = 0; !options.lookahead && k < waypoints.size(); ++k) {
    o << "<circle class=\"waypoint\" r=\"" << 5 * stroke << "\" fill=\"white\" stroke=\"black\" "
      << "stroke-width=\"" << stroke << "\" cx=\"" << px(waypoints[k][0]) << "\" cy=\""
      << py(waypoints[k][1]) << "\"><title>waypoint " << k + 1 << "</title></circle>\n";
  }
  if (!steps.empty()) {
    o << "<circle class=\"start\" r=\"" << 5 * stroke << "\" fill=\"#009e73\" cx=\""
      << px(steps.front().x) << "\" cy=\"" << py(steps.front().y)
      << "\"><title>start</title></circle>\n<circle class=\"end\" r=\"" << 5 * stroke
      << "\" fill=\"#d55e00\" cx=\"" << px(steps.back().x) << "\" cy=\"" << py(steps.back().y)
      << "\"><title>end</title></circle>\n";
  }
  // A scale bar: the round length (1, 2 or 5 times a power of ten) nearest a fifth of the width.
  const double target = g.width() / 5.0;
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  double bar = decade;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade <= target) bar = m * decade;
  const double bar_px = bar / small.geometry.cell_x, x0 = 0.04 * w, y0 = 0.95 * h;
  o << "<g class=\"scale\"><rect x=\"" << x0 - 4 * stroke << "\" y=\"" << y0 - 16 * stroke
    << "\" width=\"" << bar_px + 8 * stroke << "\" height=\"" << 22 * stroke
    << "\" fill=\"white\" opacity=\"0.8\"/><line x1=\"" << x0 << "\" y1=\"" << y0 << "\" x2=\""
    << x0 + bar_px << "\" y2=\"" << y0 << "\" stroke=\"black\" stroke-width=\"" << 3 * stroke
    << "\"/><text x=\"" << x0 << "\" y=\"" << y0 - 5 * stroke << "\" font-size=\"" << 12 * stroke
    << "\">" << format_number(bar) << " m</text></g>\n";
  o << "</svg>\n<p>The body's path (blue; start green, end red, "
    << (options.lookahead ? "the planned route dashed white" : "waypoints white") << ") and the "
    << "wheels' tracks (orange) over the hillshade coloured by soil";
  for (std::size_t k = 0; k < soils.soils.size(); ++k) {
    o << (k == 0 ? " (" : ", ")
      << "<span class=\"swatch\" style=\"background:" << io::css_colour(soil_colour(k))
      << "\"></span> " << io::escape_html(soils.soils[k]);
  }
  o << (soils.soils.empty() ? "" : ")") << "; north up, " << format_number(g.width()) << " m x "
    << format_number(g.height()) << " m.</p>\n";

  if (!steps.empty()) o << io::scene_view_html(scene_of(steps, v, dem, soils));

  // Along the path: the distance along the ground from the start at each step.
  std::vector<double> along;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const DriveStep& a = steps[i == 0 ? 0 : i - 1];
    const DriveStep& b = steps[i];
    along.push_back((along.empty() ? 0.0 : along.back()) +
                    std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) +
                              (b.z - a.z) * (b.z - a.z)));
  }
  const auto profile = [&](const std::string& title, const std::string& y_label,
                           double (*value)(const DriveStep&)) {
    io::PlotSpec p;
    p.title = title;
    p.x_label = "distance along the path [m]";
    p.y_label = y_label;
    p.empty_note = "no data: the drive has no steps";
    p.legend = false;  // the title names the one series
    io::PlotSeries s{title, {}};
    for (std::size_t i = 0; i < steps.size(); ++i)
      s.points.push_back({along[i], value(steps[i]), true});
    p.series.push_back(std::move(s));
    return io::svg_plot(p);
  };
  o << "<h2>Along the path</h2>\n<div class=\"plots\">\n"
    << profile("Elevation", "height of the body's reference point [m]",
               [](const DriveStep& st) { return st.z; })
    << profile("Power", "electrical power [W]", [](const DriveStep& st) { return st.power; })
    << "</div>\n";

  // Per wheel: one small plot each, on shared axes (small multiples).
  const auto per_wheel_plots = [&](const std::string& what, const std::string& y_label,
                                   double (*value)(const DriveStep&, std::size_t)) {
    double lo = 0.0, hi = 0.0;
    for (const DriveStep& st : steps) {
      for (std::size_t k = 0; k < wheels; ++k) {
        lo = std::min(lo, value(st, k));
        hi = std::max(hi, value(st, k));
      }
    }
    std::string out;
    for (std::size_t k = 0; k < wheels; ++k) {
      io::PlotSpec p =
          time_plot(steps, what + ": " + wheel_label(v, k), y_label, {wheel_label(v, k)}, value);
      p.y_span = {lo, hi};
      out += io::svg_plot(p);
    }
    return out;
  };
  o << "<h2>Time plots</h2>\n<div class=\"plots\">\n"
    << io::svg_plot(time_plot(
           steps, "Speed", "ground speed [m/s]", {"speed"},
           // Rounded to 1 nm/s: a steady speed is a flat line.
           [](const DriveStep& s, std::size_t) { return std::round(s.speed * 1e9) / 1e9; }))
    << io::svg_plot(time_plot(steps, "Power", "electrical power [W]", {"power"},
                              [](const DriveStep& s, std::size_t) { return s.power; }))
    << "</div>\n<h3>Slip per wheel (one scale)</h3>\n<div class=\"plots small\">\n"
    << per_wheel_plots("Slip", "slip [-]",
                       [](const DriveStep& s, std::size_t k) { return s.wheels[k].slip; })
    << "</div>\n<h3>Torque per wheel (one scale)</h3>\n<div class=\"plots small\">\n"
    << per_wheel_plots("Torque", "torque [N m]",
                       [](const DriveStep& s, std::size_t k) { return s.wheels[k].torque; })
    << "</div>\n"
    << io::html_page_end();
  return o.str();
}

std::vector<std::size_t> written_steps(const DriveResult& r, const StepSelection& selection) {
  const std::size_t n = r.steps.size();
  std::vector<std::size_t> out;
  switch (selection.kind) {
    case StepSelection::Kind::all:
      for (std::size_t i = 0; i < n; ++i)
        out.push_back(i);
      break;
    case StepSelection::Kind::none:
      break;
    case StepSelection::Kind::every_count: {
      const std::size_t every = std::max<std::size_t>(selection.count, 1);
      for (std::size_t i = 0; i < n; i += every)
        out.push_back(i);
      if (n > 0 && out.back() != n - 1) out.push_back(n - 1);
      break;
    }
    case StepSelection::Kind::every_distance: {
      // The distance travelled when step i starts: the steps before it, each its speed over its
      // time step (the simulation's own sum, DriveResult::distance).
      double travelled = 0.0, next = selection.distance;
      for (std::size_t i = 0; i < n; ++i) {
        if (i > 0) travelled += r.steps[i - 1].speed * (r.steps[i].t - r.steps[i - 1].t);
        if (i == 0) {
          out.push_back(i);
        } else if (travelled >= next) {
          out.push_back(i);
          next = (std::floor(travelled / selection.distance) + 1.0) * selection.distance;
        }
      }
      if (n > 0 && out.back() != n - 1) out.push_back(n - 1);
      break;
    }
  }
  return out;
}

json::Value drive_json(const DriveResult& r, const Vehicle& v, const DriveOptions& d,
                       const SoilMap& map, const StepSelection& selection) {
  json::Array steps;
  for (const std::size_t i : written_steps(r, selection)) {
    const DriveStep& s = r.steps[i];
    json::Array wheels;
    for (std::size_t k = 0; k < s.wheels.size(); ++k) {
      const DriveWheel& w = s.wheels[k];
      const auto [axle, rut] = axle_and_rut(v, k);
      json::Object wheel{{"axle", axle},
                         {"rut", rut},
                         {"label", wheel_label(v, k)},
                         {"normal_load", w.normal_load},
                         {"drawbar_pull", w.drawbar_pull},
                         {"slip", w.slip},
                         {"torque", w.torque},
                         {"sinkage", w.sinkage},
                         {"contact_angle", w.contact_angle},
                         {"soil", map.soils[static_cast<std::size_t>(w.soil)]},
                         {"pass", w.pass}};
      // What its motor gives at its spin, for a vehicle with `wheels.motor` (null when the
      // wheel is undriven or off the ground).
      if (v.wheels && v.wheels->motor) {
        wheel.emplace_back("motor_torque",
                           w.motor_torque ? json::Value(*w.motor_torque) : json::Value(nullptr));
      }
      wheels.push_back(std::move(wheel));
    }
    steps.push_back(json::Object{{"t", s.t},
                                 {"x", s.x},
                                 {"y", s.y},
                                 {"z", s.z},
                                 {"roll", s.roll},
                                 {"pitch", s.pitch},
                                 {"yaw", s.yaw},
                                 {"speed", s.speed},
                                 {"slip", s.slip},
                                 {"power", s.power},
                                 {"energy", s.energy},
                                 {"common", s.common},
                                 {"drift", s.drift},
                                 {"scrub_moment", s.scrub_moment},
                                 {"wheels", std::move(wheels)}});
  }
  const std::size_t written = steps.size();
  return json::Object{{"summary", drive_summary_json(r, v, d)},
                      {"steps_selection", selection.text},
                      {"steps_written", written},
                      {"steps", std::move(steps)}};
}

namespace {

// A writer of JSON laid out as json::dump lays it out (two spaces a level, `"key": value`), for
// the drive's steps.
class StepWriter {
 public:
  StepWriter(std::string& out, const std::function<void(std::string_view)>& sink)
      : out_(out), sink_(sink) {}

  // Hands the text so far to the sink once it holds more than 64 kB (so that the whole document
  // is never in memory at once).
  void flush_if_full() {
    if (out_.size() < (std::size_t{1} << 16)) return;
    sink_(out_);
    out_.clear();
  }

  void open(char bracket) {
    out_.push_back(bracket);
    ++depth_;
    first_ = true;
  }
  void close(char bracket) {
    --depth_;
    if (!first_) newline();  // an empty array or object stays `[]` or `{}`
    out_.push_back(bracket);
    first_ = false;
  }
  // The start of the next item of an array.
  void item() {
    if (!first_) out_.push_back(',');
    newline();
    first_ = false;
  }
  // The start of the next member of an object: `"key": `.
  void key(const char* name) {
    item();
    out_.push_back('"');
    out_.append(name);
    out_.append("\": ");
  }
  void number(double x) {  // finite: write_drive_json checks every number first
    char buffer[64];
    char* end = nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, x);
    out_.append(buffer, static_cast<std::size_t>(end - buffer));
  }
  void integer(long long v) { out_.append(std::to_string(v)); }
  void boolean(bool v) { out_.append(v ? "true" : "false"); }
  void null() { out_.append("null"); }
  // A string: printable ASCII without quote or backslash as it is, anything else as
  // nlohmann/json escapes it.
  void string(const std::string& text) {
    const bool plain = std::all_of(text.begin(), text.end(), [](char c) {
      return c >= 0x20 && c < 0x7f && c != '"' && c != '\\';
    });
    if (plain) {
      out_.push_back('"');
      out_.append(text);
      out_.push_back('"');
    } else {
      out_.append(json::Value(text).dump(-1, ' ', false, json::Value::error_handler_t::replace));
    }
  }
  // Continues an object already written `depth` levels deep, after its members so far.
  void continue_object(int depth) {
    depth_ = depth;
    first_ = false;
  }

 private:
  void newline() {
    out_.push_back('\n');
    out_.append(static_cast<std::size_t>(2 * depth_), ' ');
  }
  std::string& out_;
  const std::function<void(std::string_view)>& sink_;
  int depth_ = 0;
  bool first_ = true;
};

}  // namespace

void write_drive_json(const DriveResult& r, const Vehicle& v, const DriveOptions& d,
                      const SoilMap& map, const StepSelection& selection,
                      const std::function<void(std::string_view)>& sink) {
  const std::vector<std::size_t> written = written_steps(r, selection);
  // The members before the steps through the JSON value: `{ ... "steps_written": N` without the
  // closing line.
  std::string out = json::dump(json::Object{{"summary", drive_summary_json(r, v, d)},
                                            {"steps_selection", selection.text},
                                            {"steps_written", written.size()}});
  out.resize(out.size() - 3);  // "\n}\n"
  const bool motor = v.wheels && v.wheels->motor;
  std::size_t wheels = 0;  // the most any step has (every step of a simulation has them all)
  for (const std::size_t i : written)
    wheels = std::max(wheels, r.steps[i].wheels.size());
  // Each wheel's axle, rut and label, once.
  std::vector<std::pair<int, int>> place(wheels);
  std::vector<std::string> labels(wheels);
  for (std::size_t k = 0; k < wheels; ++k) {
    place[k] = axle_and_rut(v, k);
    labels[k] = wheel_label(v, k);
  }
  // Every number is checked before a byte goes to the sink, so that a non-finite one throws
  // with nothing handed over.
  for (const std::size_t i : written) {
    const DriveStep& s = r.steps[i];
    for (const double x : {s.t, s.x, s.y, s.z, s.roll, s.pitch, s.yaw, s.speed, s.slip, s.power,
                           s.energy, s.drift, s.scrub_moment})
      terramech::require_finite(x);
    for (const DriveWheel& wh : s.wheels) {
      for (const double x : {wh.normal_load, wh.drawbar_pull, wh.slip, wh.torque, wh.sinkage,
                             wh.contact_angle, wh.motor_torque.value_or(0.0)})
        terramech::require_finite(x);
    }
  }
  out.reserve((std::size_t{1} << 16) + 4096 + wheels * 512);
  StepWriter w(out, sink);
  w.continue_object(1);
  w.key("steps");
  w.open('[');
  for (const std::size_t i : written) {
    const DriveStep& s = r.steps[i];
    w.flush_if_full();
    w.item();
    w.open('{');
    const std::pair<const char*, double> figures[] = {
        {"t", s.t},       {"x", s.x},         {"y", s.y},          {"z", s.z},
        {"roll", s.roll}, {"pitch", s.pitch}, {"yaw", s.yaw},      {"speed", s.speed},
        {"slip", s.slip}, {"power", s.power}, {"energy", s.energy}};
    for (const auto& [name, value] : figures) {
      w.key(name);
      w.number(value);
    }
    w.key("common");
    w.boolean(s.common);
    w.key("drift");
    w.number(s.drift);
    w.key("scrub_moment");
    w.number(s.scrub_moment);
    w.key("wheels");
    w.open('[');
    for (std::size_t k = 0; k < s.wheels.size(); ++k) {
      const DriveWheel& wh = s.wheels[k];
      w.item();
      w.open('{');
      w.key("axle");
      w.integer(place[k].first);
      w.key("rut");
      w.integer(place[k].second);
      w.key("label");
      w.string(labels[k]);
      const std::pair<const char*, double> forces[] = {{"normal_load", wh.normal_load},
                                                       {"drawbar_pull", wh.drawbar_pull},
                                                       {"slip", wh.slip},
                                                       {"torque", wh.torque},
                                                       {"sinkage", wh.sinkage},
                                                       {"contact_angle", wh.contact_angle}};
      for (const auto& [name, value] : forces) {
        w.key(name);
        w.number(value);
      }
      w.key("soil");
      w.string(map.soils[static_cast<std::size_t>(wh.soil)]);
      w.key("pass");
      w.integer(wh.pass);
      if (motor) {
        w.key("motor_torque");
        if (wh.motor_torque) {
          w.number(*wh.motor_torque);
        } else {
          w.null();
        }
      }
      w.close('}');
    }
    w.close(']');
    w.close('}');
  }
  w.close(']');
  out.append("\n}\n");
  sink(out);
}

std::string drive_json_text(const DriveResult& r, const Vehicle& v, const DriveOptions& d,
                            const SoilMap& map, const StepSelection& selection) {
  std::string text;
  write_drive_json(r, v, d, map, selection, [&text](std::string_view part) { text += part; });
  return text;
}

std::string drive_csv(const DriveResult& r, const Vehicle& vehicle,
                      const StepSelection& selection) {
  // Angles in degrees, as every text and CSV (README, "Formats"); radians only in the JSON.
  std::string csv = "t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg,speed_m_s,slip,power_W,energy_J";
  const std::size_t n = r.steps.empty() ? 0 : r.steps.front().wheels.size();
  for (std::size_t k = 0; k < n; ++k) {
    const auto [axle, rut] = axle_and_rut(vehicle, k);
    const std::string w = element_column(ElementKind::wheel, axle, rut) + '_';
    for (const char* column :
         {"normal_load_N", "drawbar_pull_N", "slip", "torque_N_m", "sinkage_m"})
      csv.append(",").append(w).append(column);
  }
  csv += "\n";
  for (const std::size_t i : written_steps(r, selection)) {
    const DriveStep& s = r.steps[i];
    std::string line;
    for (const double v :
         {s.t, s.x, s.y, s.z, s.roll / units::kRadiansPerDegree, s.pitch / units::kRadiansPerDegree,
          s.yaw / units::kRadiansPerDegree, s.speed, s.slip, s.power, s.energy}) {
      if (!line.empty()) line.push_back(',');
      line.append(json::number(v));
    }
    for (const DriveWheel& w : s.wheels) {
      for (const double v : {w.normal_load, w.drawbar_pull, w.slip, w.torque, w.sinkage}) {
        line.push_back(',');
        line.append(json::number(v));
      }
    }
    csv += line + "\n";
  }
  return csv;
}

std::string drive_text(const DriveResult& r, const Vehicle& v, const DriveOptions& d,
                       const std::string& terrain) {
  std::ostringstream t;
  t << "terramech drive: " << v.id << " on " << terrain << "\n"
    << "  evaluation    " << evaluation_line(v, d.performance) << "\n"
    << "  traction      "
    << (d.optimal_traction
            ? "optimal (the least power at each step)"
            : std::string(equilibrium_name(d.performance.equilibrium)) + " equilibrium")
    << "\n"
    << "  status        " << drive_status_name(r.status) << ": " << r.reason << "\n"
    << "  distance      " << format_number(r.distance) << " m along the ground ("
    << format_number(r.horizontal_distance) << " m in plan) in " << format_number(r.duration)
    << " s (" << r.steps.size() << " steps of " << format_number(d.dt) << " s)\n"
    << "  energy        " << format_number(r.energy) << " J, mean power "
    << format_number(r.mean_power) << " W\n";
  if (d.planned_energy) {
    t << "  planned       " << format_number(*d.planned_energy) << " J along the route";
    if (*d.planned_energy > 0.0) {
      t << " (driven " << format_number(100.0 * std::abs(r.energy / *d.planned_energy - 1.0), 3)
        << " % " << (r.energy >= *d.planned_energy ? "above" : "below") << " it)";
    }
    t << "\n";
  }
  t << "  mean slip     " << format_number(r.mean_slip, 3) << "\n"
    << "  max torque    " << per_wheel(v, r.max_torque) << " N m\n";
  if (!r.steps.empty()) {
    const DriveStep& last = r.steps.back();
    t << "  final pose    x " << format_number(last.x) << " m, y " << format_number(last.y)
      << " m, z " << format_number(last.z) << " m, pitch "
      << format_number(last.pitch / units::kRadiansPerDegree, 3) << " deg, roll "
      << format_number(last.roll / units::kRadiansPerDegree, 3) << " deg, yaw "
      << format_number(last.yaw / units::kRadiansPerDegree, 3) << " deg\n";
  }
  if (r.common_steps > 0) {
    t << "  " << r.common_steps
      << " steps needed the wheels to push together (no wheel-by-wheel balance)\n";
  }
  for (const auto& w : r.warnings)
    t << "  warning: " << w << "\n";
  t << "  simulated in " << format_number(r.wall_time, 3) << " s of wall time\n";
  return t.str();
}

}  // namespace terramech
