#include "terramech/app/inputs.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "terramech/app/face.hpp"
#include "terramech/app/run_files.hpp"
#include "terramech/app/warnings.hpp"
#include "terramech/catalog/catalog.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/id.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/message.hpp"
#include "terramech/performance/evaluation_document.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/terrain/raster_io.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

namespace terramech::app {

double option_quantity(const std::string& name, const std::string& text, QuantityKind kind) {
  try {
    return parse_quantity(text, kind, BareNumber::si);
  } catch (const InputError& e) {
    throw InputError(spelled(name) + ": " + e.what());
  }
}

double physical_minimum(QuantityKind kind) {
  switch (kind) {
    case QuantityKind::length:
      return 1e-4;  // 0.1 mm
    case QuantityKind::force:
      return 1e-3;
    case QuantityKind::speed:
      return 1e-6;
    case QuantityKind::acceleration:
      return 1e-3;
    default:
      return 1e-6;
  }
}

double option_in_range(const std::string& name, const std::string& text, QuantityKind kind,
                       double min, double max, bool min_inclusive) {
  const double v = option_quantity(name, text, kind);
  const bool above = min_inclusive ? v >= min : v > min;
  if (!above || v > max) {
    throw InputError(spelled(name) + ": must be in " + std::string(min_inclusive ? "[" : "(") +
                     format_number(min) + ", " + format_number(max) + "] (SI: " + describe(kind) +
                     "), got \"" + one_line(text) + "\"");
  }
  // Above an exclusive zero, a value smaller than anything physical (1e-308) would only make
  // the results overflow.
  if (!min_inclusive && min == 0.0 && v < physical_minimum(kind)) {
    throw InputError(spelled(name) + ": must be at least " + format_number(physical_minimum(kind)) +
                     " (SI: " + describe(kind) + ") to be physical, got \"" + one_line(text) +
                     "\"");
  }
  return v;
}

std::string quantity_placeholder(QuantityKind kind) {
  switch (kind) {
    case QuantityKind::dimensionless:
      return "NUMBER";
    case QuantityKind::length:
      return "LENGTH";
    case QuantityKind::angle:
      return "ANGLE";
    case QuantityKind::pressure:
      return "PRESSURE";
    case QuantityKind::force:
      return "FORCE";
    case QuantityKind::mass:
      return "MASS";
    case QuantityKind::density:
      return "DENSITY";
    case QuantityKind::acceleration:
      return "ACCELERATION";
    case QuantityKind::speed:
      return "SPEED";
    case QuantityKind::torque:
      return "TORQUE";
    case QuantityKind::power:
      return "POWER";
    case QuantityKind::angular_speed:
      return "ANGULAR_SPEED";
    case QuantityKind::energy_per_length:
      return "ENERGY/LENGTH";
    case QuantityKind::force_per_volume:
      return "FORCE/VOLUME";
    case QuantityKind::area:
      return "AREA";
    case QuantityKind::volume:
      return "VOLUME";
    case QuantityKind::time:
      return "TIME";
    case QuantityKind::cohesive_modulus:
      return "K_C";
    case QuantityKind::frictional_modulus:
      return "K_PHI";
  }
  return "VALUE";  // not reached: every kind is named above
}

Fields fields(GravityOptions& o) {
  return {{.name = "body",
           .target = &o.body,
           .help = "Body whose gravity applies",
           .choices = {"earth", "mars", "moon"},
           .shown_default = "earth",
           .excludes = {"gravity"}},
          {.name = "gravity",
           .kind = FieldKind::quantity,
           .target = &o.gravity,
           .help = "Gravity as an acceleration, e.g. 3.71 m/s^2 (bare number: m/s^2)",
           .quantity = QuantityKind::acceleration,
           .excludes = {"body"}}};
}

double resolve_gravity(const GravityOptions& options) {
  if (!options.gravity.empty()) {
    return option_in_range("--gravity", options.gravity, QuantityKind::acceleration, 0.0, 100.0);
  }
  return body_gravity(options.body);
}

Fields fields(SoilOptions& o) {
  return {{.name = "soil",
           .kind = FieldKind::path,
           .target = &o.soil,
           .help = "Soil id (in the soil directory) or path to a soil file",
           .required = true},
          {.name = "soil_dir",
           .kind = FieldKind::path,
           .target = &o.soil_dir,
           .help = "Soil directory (default: $TERRAMECH_SOIL_DIR, then the project's soils/)"}};
}

std::filesystem::path soil_directory(const std::string& soil_dir_option) {
  return catalog::directory(catalog::Kind::soil, soil_dir_option);
}

namespace {

// Resolves an id in `dir`, or a path, to an existing file through the catalog, and notes it as
// an input of the run (which no output may replace).
std::filesystem::path resolve(const std::string& spec, const std::filesystem::path& dir,
                              catalog::Kind kind, const std::string& option,
                              const std::string& dir_option,
                              const std::filesystem::path& base = {}) {
  const std::filesystem::path file =
      catalog::resolve(kind, spec, dir, {spelled(option), spelled(dir_option)}, base);
  note_input(file);
  return file;
}

}  // namespace

std::filesystem::path find_soil_path(const SoilOptions& options) {
  return resolve(options.soil, soil_directory(options.soil_dir), catalog::Kind::soil, "--soil",
                 "--soil-dir");
}

Soil find_soil(const std::string& spec, const std::string& soil_dir_option,
               const std::filesystem::path& base) {
  return load_soil_file(resolve(spec, soil_directory(soil_dir_option), catalog::Kind::soil,
                                "--soil", "--soil-dir", base));
}

Soil find_soil(const SoilOptions& options) {
  return find_soil(options.soil, options.soil_dir);
}

std::filesystem::path vehicle_directory(const std::string& vehicle_dir_option) {
  return catalog::directory(catalog::Kind::vehicle, vehicle_dir_option);
}

std::filesystem::path find_vehicle_path(const std::string& spec,
                                        const std::string& vehicle_dir_option,
                                        const std::filesystem::path& base) {
  return resolve(spec, vehicle_directory(vehicle_dir_option), catalog::Kind::vehicle, "VEHICLE",
                 "--vehicle-dir", base);
}

Vehicle load_vehicle_reporting(const std::filesystem::path& file) {
  LoadedVehicle loaded = read_vehicle_file(file);
  for (const std::string& w : loaded.warnings)
    warn(w);
  return std::move(loaded.vehicle);
}

Vehicle find_vehicle(const std::string& spec, const std::string& vehicle_dir_option,
                     const std::filesystem::path& base) {
  return load_vehicle_reporting(find_vehicle_path(spec, vehicle_dir_option, base));
}

std::vector<double> parse_values(const std::string& option, const std::string& text,
                                 QuantityKind kind, std::size_t max_points) {
  const auto first = text.find(':');
  if (first == std::string::npos) return {option_quantity(option, text, kind)};
  const auto second = text.find(':', first + 1);
  if (second == std::string::npos || text.find(':', second + 1) != std::string::npos) {
    throw InputError(spelled(option) + ": a range is start:stop:step, e.g. 0:1:0.05, got \"" +
                     text + "\"");
  }
  const double start = option_quantity(option, text.substr(0, first), kind);
  const double stop = option_quantity(option, text.substr(first + 1, second - first - 1), kind);
  const double step = option_quantity(option, text.substr(second + 1), kind);
  if (!(step > 0.0))
    throw InputError(spelled(option) + ": step must be positive, got \"" + text + "\"");
  if (stop < start) {
    throw InputError(spelled(option) + ": stop must not be below start, got \"" + text + "\"");
  }
  const double count = std::floor((stop - start) / step + 1e-9) + 1.0;
  if (count > static_cast<double>(max_points)) {
    throw InputError(spelled(option) + ": at most " + std::to_string(max_points) + " points, got " +
                     format_number(count) + " from \"" + text + "\"");
  }
  std::vector<double> values;
  for (int k = 0; k < static_cast<int>(count); ++k) {
    values.push_back(std::min(stop, start + k * step));
  }
  return values;
}

SlipSpec parse_slip(const std::string& text, bool braked) {
  SlipSpec spec;
  spec.values = parse_values("--slip", text, QuantityKind::dimensionless);
  spec.is_range = text.find(':') != std::string::npos;
  if (spec.is_range) {
    const auto first = text.find(':');
    const auto second = text.find(':', first + 1);
    spec.start = spec.values.front();
    spec.stop = option_quantity("--slip", text.substr(first + 1, second - first - 1),
                                QuantityKind::dimensionless);
    spec.step = option_quantity("--slip", text.substr(second + 1), QuantityKind::dimensionless);
  }
  const double low = braked ? -1.0 : 0.0;
  for (const double v : spec.values) {
    if (!(v >= low && v <= 1.0) || (spec.is_range && !(spec.stop <= 1.0))) {
      throw InputError(braked ? spelled("slip") +
                                    ": slip must be in [-1, 1] (negative: braked), got \"" + text +
                                    "\""
                              : spelled("slip") +
                                    ": slip must be in [0, 1] (driven wheel; 0.2 or 20 %; "
                                    "braked wheels need " +
                                    spelled("model") + " wong-reece), got \"" + text + "\"");
    }
  }
  return spec;
}

unsigned long long whole_number_option(const std::string& name, const std::string& text,
                                       unsigned long long lo, unsigned long long hi) {
  unsigned long long n = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, n);
  if (ec != std::errc{} || ptr != end || n < lo || n > hi) {
    throw InputError(spelled(name) + ": must be a whole number from " + std::to_string(lo) +
                     " to " + std::to_string(hi) + ", got \"" + one_line(text) + "\"");
  }
  return n;
}

Fields fields(GrouserOptions& o) {
  return {{.name = "grousers",
           .kind = FieldKind::whole,
           .target = &o.count,
           .help = "Number of grousers (around the rim, along a track)"},
          {.name = "grouser_height",
           .kind = FieldKind::quantity,
           .target = &o.height,
           .help = "Grouser height, e.g. 1 cm (bare number: m)",
           .quantity = QuantityKind::length}};
}

Grousers parse_grousers(const GrouserOptions& options) {
  Grousers g;
  if (options.count.empty() && options.height.empty()) return g;
  if (options.count.empty() || options.height.empty()) {
    throw InputError(spelled("grousers") + " and " + spelled("grouser_height") +
                     " go together; give both or neither");
  }
  int n = 0;
  const auto [ptr, ec] =
      std::from_chars(options.count.data(), options.count.data() + options.count.size(), n);
  if (ec != std::errc{} || ptr != options.count.data() + options.count.size() || n < 1 ||
      n > 1000) {
    throw InputError(spelled("grousers") + ": must be a whole number from 1 to 1000, got \"" +
                     options.count + "\"");
  }
  g.count = n;
  g.height = option_in_range("--grouser-height", options.height, QuantityKind::length, 0.0, 10.0);
  return g;
}

BulldozingOnset parse_bulldozing(const std::string& word) {
  // The words were checked against kBulldozingWords by the option's choices.
  return bulldozing_from_word(word).value_or(kDefaultBulldozing);
}

ModelChoice parse_model(const std::string& word) {
  if (word == "bekker") return {WheelModel::bekker, nullptr};
  if (word == "wong-reece") return {WheelModel::wong_reece, nullptr};
  if (word.starts_with("test-data:")) {
    return {WheelModel::test_data, load_test_data_wheel(word.substr(10))};
  }
  return {kDefaultWheelModel, nullptr};
}

std::string model_word(WheelModel model) {
  return wheel_model_name(model);
}

Field model_field(std::string& model) {
  static const std::string help =
      "Wheel model: wong-reece (stress integrals), bekker (closed form) or test-data:FILE.csv "
      "(measured wheel tests in the compare format); default " +
      model_word(kDefaultWheelModel) + ", the closer to measured wheels (docs/models.md)";
  static const std::string shown = model_word(kDefaultWheelModel);
  return {.name = "model", .target = &model, .help = help, .shown_default = shown};
}

Field bulldozing_field(std::string& bulldozing) {
  static const std::string help =
      "Bekker wheels' bulldozing: none, onset (ramp from 0.04 D to 0.08 D of sinkage), "
      "threshold (above 0.06 D, RMPET) or full (Bekker at any sinkage); default " +
      std::string(bulldozing_word(kDefaultBulldozing)) +
      ", the one that agrees with measured wheels (docs/models.md section 3)";
  static const std::string shown(bulldozing_word(kDefaultBulldozing));
  return {.name = "bulldozing",
          .target = &bulldozing,
          .help = help,
          .choices = {std::begin(kBulldozingWords), std::end(kBulldozingWords)},
          .shown_default = shown};
}

Fields fields(WheelModelOptions& o) {
  return {model_field(o.model),
          bulldozing_field(o.bulldozing),
          {.name = "slip_limit",
           .kind = FieldKind::quantity,
           .target = &o.slip_limit,
           .help = "Largest operating slip",
           .shown_default = "0.8"},
          {.name = "efficiency",
           .kind = FieldKind::quantity,
           .target = &o.efficiency,
           .help = "Drive efficiency, mechanical to electrical",
           .shown_default = "1"}};
}

Fields vehicle_on_terrain_fields(std::string& vehicle, std::string& vehicle_dir,
                                 std::string& terrain) {
  return Fields{{.name = "VEHICLE",
                 .kind = FieldKind::path,
                 .target = &vehicle,
                 .help = "Vehicle id or path",
                 .required = true},
                {.name = "vehicle_dir",
                 .kind = FieldKind::path,
                 .target = &vehicle_dir,
                 .help = "Vehicle directory"},
                {.name = "terrain",
                 .kind = FieldKind::path,
                 .target = &terrain,
                 .help = "The DEM (GeoTIFF, ESRI ASCII, PGM, any GDAL raster)",
                 .required = true}};
}

Fields fields(SoilOrMapInputs& o, std::string_view map_help) {
  return {{.name = "soil",
           .kind = FieldKind::path,
           .target = &o.soil,
           .help = "One soil everywhere (id or path)",
           .excludes = {"soil_map"}},
          {.name = "soil_map",
           .kind = FieldKind::path,
           .target = &o.soil_map,
           .help = map_help,
           .excludes = {"soil"}},
          {.name = "soil_dir",
           .kind = FieldKind::path,
           .target = &o.soil_dir,
           .help = "Soil directory"}};
}

SoilsOnGrid soils_on(const SoilOrMapInputs& o, const GridGeometry& grid,
                     const std::string& command) {
  SoilsOnGrid out;
  if (o.map) {
    if (!o.soil.empty() || !o.soil_map.empty()) {
      throw InputError(command + ": a soil map in memory takes the place of " + spelled("soil") +
                       " and " + spelled("soil_map") + "; give none of them");
    }
    out.map = *o.map;
    for (const std::string& id : out.map.soils)
      out.soils.push_back(find_soil(id, o.soil_dir));
    return out;
  }
  if (o.soil.empty() == o.soil_map.empty()) {
    throw InputError(command + ": give " + spelled("soil") + " S or " + spelled("soil_map") +
                     " MAP");
  }
  if (!o.soil_map.empty()) {
    note_input(o.soil_map);
    out.map = read_soil_map(o.soil_map);
    for (const std::string& id : out.map.soils)
      out.soils.push_back(find_soil(id, o.soil_dir));
  } else {
    out.soils.push_back(find_soil(o.soil, o.soil_dir));
    out.map.geometry = grid;
    out.map.cells.assign(grid.cells(), 0);
    out.map.soils = {out.soils.front().id};
  }
  return out;
}

const std::string& default_speed_text() {
  static const std::string text = format_number(PerformanceOptions{}.speed) + " m/s";
  return text;
}

const std::string& default_equilibrium_text() {
  static const std::string text = equilibrium_name(PerformanceOptions{}.equilibrium);
  return text;
}

Fields fields(EvaluationInputs& o) {
  return fields(o.wheel) +
         Fields{{.name = "speed",
                 .kind = FieldKind::quantity,
                 .target = &o.speed,
                 .help = "Vehicle speed (bare: m/s)",
                 .quantity = QuantityKind::speed,
                 .shown_default = default_speed_text()},
                {.name = "equilibrium",
                 .target = &o.equilibrium,
                 .help = "common (one slip for every driven element) or local (each driven element "
                         "balances the resistance on it, as in RPAT; where one cannot alone, all "
                         "push at one slip)",
                 .choices = {"common", "local"},
                 .shown_default = default_equilibrium_text()},
                {.name = "no_multipass",
                 .kind = FieldKind::flag,
                 .target = &o.no_multipass,
                 .help = "Following wheels on virgin soil (no rut compaction)",
                 .excludes = {"multipass"}},
                {.name = "multipass",
                 .kind = FieldKind::flag,
                 .target = &o.multipass,
                 .help = "Following wheels in the ruts of those ahead: the default, and over a "
                         "vehicle file's evaluation section that says otherwise; Bekker and "
                         "measured (test-data) wheels only: the default wong-reece model has no "
                         "ruts, every wheel on virgin soil",
                 .excludes = {"no_multipass"}}};
}

void apply_evaluation_inputs(EvaluationInputs o, const Vehicle& v, PerformanceOptions& p) {
  if (v.evaluation) {
    apply_vehicle_evaluation(*v.evaluation, p);
    if (o.wheel.model.empty() && v.evaluation->model) o.wheel.model = *v.evaluation->model;
  }
  apply_wheel_model_options(o.wheel, v, p);
  if (!o.speed.empty()) {
    p.speed = option_in_range(spelled("speed"), o.speed, QuantityKind::speed, 0.0, 100.0);
  }
  if (!o.equilibrium.empty()) {
    if (o.equilibrium != "common" && o.equilibrium != "local") {
      throw InputError(spelled("equilibrium") + ": must be common or local, got \"" +
                       one_line(o.equilibrium) + "\"");
    }
    p.equilibrium = o.equilibrium == "local" ? Equilibrium::local : Equilibrium::common;
  }
  if (o.no_multipass) {
    p.multipass = false;
  } else if (o.multipass) {
    p.multipass = true;
  }
  if (!o.other_resistance.empty()) {
    p.other_resistance_coefficient =
        option_in_range(spelled("other_resistance"), o.other_resistance,
                        QuantityKind::dimensionless, 0.0, 0.999, true);
  }
}

void check_model_word(const std::string& word) {
  if (word.empty() || word == "bekker" || word == "wong-reece") return;
  if (word.starts_with("test-data:") && word.size() > 10) return;
  throw InputError(spelled("model") + ": must be bekker, wong-reece or test-data:FILE.csv, got \"" +
                   one_line(word) + "\"");
}

void apply_wheel_model_options(const WheelModelOptions& o, const Vehicle& vehicle,
                               PerformanceOptions& p) {
  check_model_word(o.model);
  ModelChoice choice = parse_model(o.model);
  if (o.model.empty() && vehicle.wheel_test_data) {
    choice = {WheelModel::test_data, load_test_data_wheel(*vehicle.wheel_test_data)};
  }
  p.model = choice.model;
  p.test_data = choice.test_data;
  if (!o.model.empty() && p.model != WheelModel::bekker &&
      vehicle.locomotion != Locomotion::wheeled) {
    throw InputError(spelled("model") + " " + o.model + ": a wheel model; vehicle \"" + vehicle.id +
                     "\" is not wheeled");
  }
  if (p.test_data && vehicle.wheels) {
    check_test_data_geometry(*p.test_data, *vehicle.wheels, vehicle.id);
  }
  if (!o.bulldozing.empty()) p.bulldozing = parse_bulldozing(o.bulldozing);
  if (!o.slip_limit.empty()) {
    p.slip_limit =
        option_in_range("--slip-limit", o.slip_limit, QuantityKind::dimensionless, 0.0, 0.999);
  }
  if (!o.efficiency.empty()) {
    p.efficiency =
        option_in_range("--efficiency", o.efficiency, QuantityKind::dimensionless, 0.0, 1.0);
  }
}

}  // namespace terramech::app
