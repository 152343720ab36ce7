#include "drive_command.hpp"
#include "output_options.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "drive_html.hpp"
#include "output_file.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/json.hpp"
#include "terramech/io/message.hpp"
#include "terramech/terrain/feature_csv.hpp"
#include "terramech/terrain/raster_io.hpp"
#include "terramech/traverse/drive.hpp"

namespace terramech::cli {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// "X,Y" in metres (units allowed on each).
std::array<double, 2> parse_point(const std::string& text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
    throw InputError(
        "--start: expected X,Y in map coordinates (\"12.5,30\" or \"12.5 m,30 m\"), "
        "got \"" +
        text + "\"");
  }
  return {option_quantity("--start", text.substr(0, comma), QuantityKind::length),
          option_quantity("--start", text.substr(comma + 1), QuantityKind::length)};
}

// A pass map: whole counts 0..65535 on the DEM's grid.
std::vector<std::uint16_t> read_passes(const std::string& path, const GridGeometry& dem) {
  const HeightGrid g = read_dem(path);
  if (!same_geometry(g.geometry, dem)) {
    throw InputError("--passes-in: " + path + ": its grid differs from the DEM's");
  }
  std::vector<std::uint16_t> out;
  out.reserve(g.heights.size());
  for (std::size_t k = 0; k < g.heights.size(); ++k) {
    const double v = g.heights[k];
    if (!(v >= 0.0 && v <= 65535.0 && v == std::floor(v))) {
      throw InputError("--passes-in: " + path + ": cell " + std::to_string(k) +
                       " must be a whole number of passes 0..65535, got " + format_number(v));
    }
    out.push_back(static_cast<std::uint16_t>(v));
  }
  return out;
}

DriveOptions options_of(const DriveCommandOptions& o, const Vehicle& v) {
  DriveOptions d;
  if (o.start.empty()) throw InputError("drive: --start X,Y is required");
  const auto start = parse_point(o.start);
  d.start_x = start[0];
  d.start_y = start[1];
  d.heading = option_quantity("--heading", o.heading, QuantityKind::angle);
  if (!std::isfinite(d.heading)) throw InputError("--heading: must be finite");
  const int stops = !o.distance.empty() + !o.duration.empty() + !o.waypoints.empty();
  if (stops != 1) {
    throw InputError("drive: give exactly one of --distance, --duration and --waypoints");
  }
  if (!o.waypoints.empty()) d.waypoints = read_waypoints_csv(o.waypoints);
  if (!o.distance.empty()) {
    d.distance = option_in_range("--distance", o.distance, QuantityKind::length, 0.0, 1e6);
  }
  if (!o.duration.empty()) {
    d.duration = option_in_range("--duration", o.duration, QuantityKind::time, 0.0, 1e8);
  }
  d.speed = option_in_range("--speed", o.speed, QuantityKind::speed, 0.0, 100.0);
  if (!o.skid.empty()) {
    d.skid_difference = option_quantity("--skid", o.skid, QuantityKind::speed);
  }
  d.dt = option_in_range("--dt", o.dt, QuantityKind::time, 0.0, 10.0);
  d.equilibrium = o.equilibrium == "common" ? Equilibrium::common : Equilibrium::local;
  PerformanceOptions& p = d.performance;
  apply_wheel_model_options(o.wheel, v, p);
  p.multipass = !o.no_multipass;
  d.tabulate_wong_reece = !o.exact_wheels;
  p.speed = d.speed;
  p.equilibrium = d.equilibrium;
  return d;
}

json::Value summary_json(const DriveResult& r, const Vehicle& v, const DriveOptions& d) {
  json::Array torques;
  for (const double t : r.max_torque)
    torques.emplace_back(t);
  json::Array warnings;
  for (const auto& w : r.warnings)
    warnings.emplace_back(w);
  return json::Object{{"vehicle", v.id},
                      {"model", model_word(d.performance.model)},
                      {"status", std::string(drive_status_name(r.status))},
                      {"reason", r.reason},
                      {"distance", r.distance},
                      {"duration", r.duration},
                      {"energy", r.energy},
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

std::string to_json(const DriveResult& r, const Vehicle& v, const DriveOptions& d,
                    const SoilMap& map) {
  json::Array steps;
  for (const DriveStep& s : r.steps) {
    json::Array wheels;
    for (const DriveWheel& w : s.wheels) {
      wheels.push_back(json::Object{{"normal_load", w.normal_load},
                                    {"drawbar_pull", w.drawbar_pull},
                                    {"slip", w.slip},
                                    {"torque", w.torque},
                                    {"sinkage", w.sinkage},
                                    {"contact_angle", w.contact_angle},
                                    {"soil", map.soils[static_cast<std::size_t>(w.soil)]},
                                    {"pass", w.pass}});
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
  return json::dump(json::Object{{"summary", summary_json(r, v, d)}, {"steps", std::move(steps)}}) +
         "\n";
}

std::string to_csv(const DriveResult& r) {
  std::string csv = "t_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad,speed_m_s,slip,power_W,energy_J";
  const std::size_t n = r.steps.empty() ? 0 : r.steps.front().wheels.size();
  for (std::size_t k = 1; k <= n; ++k) {
    const std::string w = "w" + std::to_string(k) + "_";
    csv += "," + w + "normal_load_N," + w + "drawbar_pull_N," + w + "slip," + w + "torque_N_m," +
           w + "sinkage_m";
  }
  csv += "\n";
  for (const DriveStep& s : r.steps) {
    std::string line;
    for (const double v :
         {s.t, s.x, s.y, s.z, s.roll, s.pitch, s.yaw, s.speed, s.slip, s.power, s.energy}) {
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

std::string to_text(const DriveResult& r, const Vehicle& v, const DriveOptions& d,
                    const std::string& terrain) {
  std::ostringstream t;
  t << "terramech drive: " << v.id << " on " << terrain << " (" << model_word(d.performance.model)
    << " wheels, " << (d.equilibrium == Equilibrium::local ? "local" : "common")
    << " equilibrium)\n"
    << "  status        " << drive_status_name(r.status) << ": " << r.reason << "\n"
    << "  distance      " << sig(r.distance) << " m in " << sig(r.duration) << " s ("
    << r.steps.size() << " steps of " << sig(d.dt) << " s)\n"
    << "  energy        " << sig(r.energy) << " J, mean power " << sig(r.mean_power) << " W\n"
    << "  mean slip     " << sig(r.mean_slip, 3) << "\n"
    << "  max torque    ";
  for (std::size_t k = 0; k < r.max_torque.size(); ++k) {
    t << (k ? ", " : "") << sig(r.max_torque[k]);
  }
  t << " N m (per wheel, rut by rut, front first)\n";
  if (!r.steps.empty()) {
    const DriveStep& last = r.steps.back();
    t << "  final pose    x " << sig(last.x) << " m, y " << sig(last.y) << " m, z " << sig(last.z)
      << " m, pitch " << sig(last.pitch / kDeg, 3) << " deg, roll " << sig(last.roll / kDeg, 3)
      << " deg, yaw " << sig(last.yaw / kDeg, 3) << " deg\n";
  }
  if (r.common_steps > 0) {
    t << "  " << r.common_steps
      << " steps needed the wheels to push together (no wheel-by-wheel balance)\n";
  }
  for (const auto& w : r.warnings)
    t << "  warning: " << w << "\n";
  t << "  simulated in " << sig(r.wall_time, 3) << " s of wall time\n";
  return t.str();
}

}  // namespace

CLI::App* setup_drive(CLI::App& app, DriveCommandOptions& o) {
  auto* cmd = app.add_subcommand(kDriveCommand.name, kDriveCommand.description);
  cmd->add_option("VEHICLE", o.vehicle, "Vehicle id or path")->type_name("")->required();
  cmd->add_option("--vehicle-dir", o.vehicle_dir, "Vehicle directory");
  cmd->add_option("--terrain", o.terrain, "The DEM (GeoTIFF, ESRI ASCII, PGM, any GDAL raster)")
      ->required();
  auto* soil = cmd->add_option("--soil", o.soil, "One soil everywhere (id or path)");
  auto* map = cmd->add_option("--soil-map", o.soil_map, "A soil map of the DEM's grid");
  soil->excludes(map);
  map->excludes(soil);
  cmd->add_option("--soil-dir", o.soil_dir, "Soil directory");
  cmd->add_option("--start", o.start, "Start X,Y in map coordinates (bare: m)")
      ->type_name(quantity_placeholder(QuantityKind::length) + "," +
                  quantity_placeholder(QuantityKind::length))
      ->required();
  add_quantity_option(*cmd, "--heading", o.heading, QuantityKind::angle,
                      "Heading, counter-clockwise from +x (bare: deg)")
      ->capture_default_str();
  add_quantity_option(*cmd, "--distance", o.distance, QuantityKind::length,
                      "Stop after this path length (bare: m)");
  add_quantity_option(*cmd, "--duration", o.duration, QuantityKind::time,
                      "Stop after this simulated time (bare: s)");
  cmd->add_option("--waypoints", o.waypoints,
                  "Follow these points (CSV: x [m],y [m]) by skid steering, stop at the last");
  add_quantity_option(*cmd, "--speed", o.speed, QuantityKind::speed,
                      "Commanded ground speed (bare: m/s)")
      ->capture_default_str();
  add_quantity_option(*cmd, "--skid", o.skid, QuantityKind::speed,
                      "Skid steering: right minus left wheel ground speed (bare: m/s)");
  add_quantity_option(*cmd, "--dt", o.dt, QuantityKind::time, "Time step (bare: s)")
      ->capture_default_str();
  add_wheel_model_options(*cmd, o.wheel);
  cmd->add_flag("--no-multipass", o.no_multipass,
                "Every wheel on virgin soil (no pass map, no ruts)");
  cmd->add_flag("--exact-wheels", o.exact_wheels,
                "Wong-Reece: the stress integrals at every step instead of the table");
  cmd->add_option("--passes-in", o.passes_in,
                  "Pass map of earlier traverses (a raster of whole counts on the DEM's grid)");
  cmd->add_option("--passes-out", o.passes_out,
                  "Write the pass map after this traverse (GeoTIFF, UInt16 band \"passes\")");
  cmd->add_option("--equilibrium", o.equilibrium, "local (each wheel, RPAT eq. 3) or common")
      ->check(CLI::IsMember({"local", "common"}))
      ->capture_default_str();
  add_output_options(*cmd, o.format, o.output, {"text", "json", "csv", "html"});
  return cmd;
}

int run_drive(const DriveCommandOptions& o) {
  const std::string format = output_format({o.format, o.output}, {"text", "json", "csv", "html"});
  if (o.soil.empty() == o.soil_map.empty()) {
    throw InputError("drive: give --soil S or --soil-map MAP");
  }
  if (!o.dem) note_input(o.terrain);
  if (!o.soil_map.empty()) note_input(o.soil_map);
  if (!o.waypoints.empty()) note_input(o.waypoints);
  if (!o.passes_in.empty()) note_input(o.passes_in);
  if (!o.output.empty()) check_not_input("-o", o.output);
  if (!o.passes_out.empty()) {
    check_not_input("--passes-out", o.passes_out);
    if (o.passes_out == o.output) throw InputError("--passes-out: the same file as -o");
    const std::string ext = lower_extension(o.passes_out);
    if (ext != ".tif" && ext != ".tiff") {
      throw InputError("--passes-out: " + o.passes_out + ": must end in .tif or .tiff (GeoTIFF)");
    }
  }
  const Vehicle vehicle = find_vehicle(o.vehicle, o.vehicle_dir);
  DriveOptions options = options_of(o, vehicle);
  const HeightGrid dem = o.dem ? *o.dem : read_dem(o.terrain);
  if (!o.passes_in.empty()) options.prior_passes = read_passes(o.passes_in, dem.geometry);
  SoilMap map;
  std::vector<Soil> soils;
  if (!o.soil_map.empty()) {
    map = read_soil_map(o.soil_map);
    for (const std::string& id : map.soils)
      soils.push_back(find_soil(id, o.soil_dir));
  } else {
    soils.push_back(find_soil(o.soil, o.soil_dir));
    map.geometry = dem.geometry;
    map.cells.assign(dem.geometry.cells(), 0);
    map.soils = {soils.front().id};
  }
  const DriveResult r = simulate_drive(vehicle, dem, map, soils, options);
  const std::string out = format == "json"   ? to_json(r, vehicle, options, map)
                          : format == "csv"  ? to_csv(r)
                          : format == "html" ? drive_page(r, vehicle, dem, o.terrain,
                                                          model_word(options.performance.model))
                                             : to_text(r, vehicle, options, o.terrain);
  if (!o.passes_out.empty()) {
    RasterLayer layer{"passes", {}, true, std::nullopt};
    for (const std::uint16_t n : pass_counts(r.passes))
      layer.values.push_back(n);
    write_geotiff_layers(o.passes_out, dem.geometry, {layer}, "--passes-out");
  }
  write_output(o.output, out);
  return 0;
}

}  // namespace terramech::cli
