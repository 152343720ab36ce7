#include "terramech/vehicle/vehicle_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "io/yaml_edit.hpp"
#include "io/yaml_fields.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/id.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/units/quantity.hpp"
#include "vehicle/vehicle_sections.hpp"

namespace terramech {
namespace {

using detail::Fields;

double positive_length(Fields& f, const std::string& key) {
  const double v = f.quantity(key, QuantityKind::length);
  f.require(v > 0.0, key, "a positive length", format_number(v) + " m");
  // Physical bounds: smaller or larger values would only make the results overflow.
  f.require(v >= 1e-4 && v <= 100.0, key, "a positive length from 0.1 mm to 100 m",
            format_number(v) + " m");
  return v;
}

std::optional<double> optional_positive_length(Fields& f, const std::string& key) {
  if (!f.has(key)) {
    (void)f.optional_quantity(key, QuantityKind::length);
    return std::nullopt;
  }
  return positive_length(f, key);
}

int count_field(Fields& f, const std::string& key, int min) {
  const int v = f.integer(key);
  f.require(v >= min && v <= 1000, key, "a whole number from " + std::to_string(min) + " to 1000",
            std::to_string(v));
  return v;
}

// Grousers by count and height, or by count alone when no source gives the height: the
// height is then left at 0 (the models take the rim as smooth) and its key listed in `unknown`.
Grousers read_grousers(Fields& parent, std::vector<std::string>& unknown) {
  Grousers g;
  auto section = parent.optional_section("grousers");
  if (!section) return g;
  g.count = count_field(*section, "count", 0);
  if (!section->has("height")) {
    (void)section->optional_quantity("height", QuantityKind::length);
    section->finish();
    if (g.count > 0) unknown.push_back(section->dotted("height"));
    return g;
  }
  g.height = section->quantity("height", QuantityKind::length);
  section->require(g.height >= 0.0, "height", "zero or positive", format_number(g.height) + " m");
  section->require(g.count > 0 || g.height == 0.0, "count", "positive when height is positive",
                   "0");
  section->finish();
  return g;
}

// `motor: {stall_torque, max_power, no_load_speed}`: each driven wheel's motor at its wheel.
std::optional<MotorEnvelope> read_motor(Fields& parent) {
  auto section = parent.optional_section("motor");
  if (!section) return std::nullopt;
  MotorEnvelope m;
  m.stall_torque = section->quantity("stall_torque", QuantityKind::torque);
  section->require(m.stall_torque >= 1e-3 && m.stall_torque <= 1e7, "stall_torque",
                   "a torque from 1 mN m to 10 MN m", format_number(m.stall_torque) + " N m");
  m.max_power = section->optional_quantity("max_power", QuantityKind::power);
  if (m.max_power) {
    section->require(*m.max_power >= 1e-3 && *m.max_power <= 1e8, "max_power",
                     "a power from 1 mW to 100 MW", format_number(*m.max_power) + " W");
  }
  m.no_load_speed = section->optional_quantity("no_load_speed", QuantityKind::angular_speed);
  if (m.no_load_speed) {
    section->require(*m.no_load_speed >= 1e-4 && *m.no_load_speed <= 1e4, "no_load_speed",
                     "a wheel speed from 0.0001 to 10000 rad/s",
                     format_number(*m.no_load_speed) + " rad/s");
  }
  section->finish();
  return m;
}

// `test_data: FILE.csv`, a path relative to the vehicle file's directory.
WheelSet read_wheels(Fields f, const std::string& origin, std::optional<std::string>& test_data,
                     std::vector<std::string>& unknown) {
  WheelSet w;
  if (auto file = f.optional_string("test_data")) {
    f.require(!file->empty(), "test_data", "the path of a wheel test data file (CSV)", "\"\"");
    const std::filesystem::path path(*file);
    test_data = (path.is_absolute() ? path : std::filesystem::path(origin).parent_path() / path)
                    .lexically_normal()
                    .string();
  }
  w.count = count_field(f, "count", 1);
  w.diameter = positive_length(f, "diameter");
  w.width = positive_length(f, "width");
  const YAML::Node driven = f.node("driven");
  if (!driven.IsDefined() || driven.IsNull() || (driven.IsScalar() && driven.Scalar() == "all")) {
    w.driven = w.count;
  } else {
    w.driven = count_field(f, "driven", 0);
    f.require(w.driven <= w.count, "driven", "at most count (" + std::to_string(w.count) + ")",
              std::to_string(w.driven));
  }
  w.grousers = read_grousers(f, unknown);
  w.motor = read_motor(f);
  if (auto per_rut = f.optional_integer("per_rut")) {
    f.require(*per_rut >= 1 && *per_rut <= w.count && w.count % *per_rut == 0, "per_rut",
              "a divisor of count (" + std::to_string(w.count) + ")", std::to_string(*per_rut));
    w.per_rut = *per_rut;
  }
  f.finish();
  return w;
}

TrackSet read_tracks(Fields f, std::vector<std::string>& unknown) {
  TrackSet t;
  t.count = count_field(f, "count", 1);
  t.contact_length = positive_length(f, "contact_length");
  t.width = positive_length(f, "width");
  t.grousers = read_grousers(f, unknown);
  f.finish();
  return t;
}

LegSet read_legs(Fields f) {
  LegSet l;
  l.count = count_field(f, "count", 1);
  l.in_stance = count_field(f, "in_stance", 1);
  f.require(l.in_stance <= l.count, "in_stance", "at most count (" + std::to_string(l.count) + ")",
            std::to_string(l.in_stance));
  Fields foot = f.section("foot");
  if (foot.has("diameter")) {
    l.foot_diameter = positive_length(foot, "diameter");
    foot.finish();
  } else {
    l.foot_length = positive_length(foot, "length");
    l.foot_width = positive_length(foot, "width");
    foot.finish({"diameter"});
  }
  l.stride = positive_length(f, "stride");
  f.finish();
  return l;
}

VehicleGeometry read_vehicle_geometry(Fields f) {
  VehicleGeometry g;
  g.wheelbase = optional_positive_length(f, "wheelbase");
  g.track_width = optional_positive_length(f, "track_width");
  g.cg_height = optional_positive_length(f, "cg_height");
  g.ground_clearance = optional_positive_length(f, "ground_clearance");
  g.length = optional_positive_length(f, "length");
  g.width = optional_positive_length(f, "width");
  f.finish();
  return g;
}

// A signed length along the body within 100 m.
double body_coordinate(Fields& f, const std::string& key, const YAML::Node& node) {
  if (!node.IsScalar()) f.fail(key, "must be a length with its unit, got " + detail::given(node));
  double v = 0.0;
  try {
    v = parse_quantity(node.Scalar(), QuantityKind::length, BareNumber::rejected);
  } catch (const InputError& e) {
    f.fail(key, e.what());
  }
  f.require(std::abs(v) <= 100.0, key, "within 100 m of the body's middle",
            format_number(v) + " m");
  return v;
}

Chassis read_chassis(Fields f, const WheelSet& wheels) {
  Chassis c;
  const std::string suspension = f.string("suspension");
  f.require(suspension == "rigid" || suspension == "rocker-bogie", "suspension",
            "rigid or rocker-bogie", "\"" + suspension + "\"");
  c.suspension =
      suspension == "rigid" ? Chassis::Suspension::rigid : Chassis::Suspension::rocker_bogie;
  if (c.suspension == Chassis::Suspension::rocker_bogie) {
    f.require(wheels.count == 6 && wheels.per_rut == 3, "suspension",
              "rocker-bogie only with six wheels in two ruts of three (per_rut: 3)",
              std::to_string(wheels.count) + " wheels, per_rut " + std::to_string(wheels.per_rut));
  }
  if (f.has("wheel_positions")) {
    const YAML::Node list = f.node("wheel_positions");
    if (!list.IsSequence() || list.size() != static_cast<std::size_t>(wheels.count)) {
      f.fail("wheel_positions", "must be a list of " + std::to_string(wheels.count) +
                                    " [x, y] pairs (one per wheel), got " + detail::given(list));
    }
    for (const YAML::Node& p : list) {
      if (!p.IsSequence() || p.size() != 2) {
        f.fail("wheel_positions",
               "each position must be [x, y] with units, got " + detail::given(p));
      }
      c.wheel_positions.push_back({body_coordinate(f, "wheel_positions", p[0]),
                                   body_coordinate(f, "wheel_positions", p[1])});
    }
  }
  if (f.has("rocker_pivot"))
    c.rocker_pivot = body_coordinate(f, "rocker_pivot", f.node("rocker_pivot"));
  if (f.has("bogie_pivot"))
    c.bogie_pivot = body_coordinate(f, "bogie_pivot", f.node("bogie_pivot"));
  if (auto a = f.optional_string("assumed")) c.assumed = *a;
  f.finish();
  return c;
}

// The `evaluation:` section: the options the vehicle is to be evaluated with.
VehicleEvaluation read_evaluation(Fields f, const std::string& origin) {
  VehicleEvaluation e;
  if (auto m = f.optional_string("model")) {
    const bool test_data = m->starts_with("test-data:") && m->size() > 10;
    f.require(*m == "bekker" || *m == "wong-reece" || test_data, "model",
              "bekker, wong-reece or test-data:FILE.csv", "\"" + *m + "\"");
    if (test_data) {
      // Relative to the vehicle file, like wheels.test_data.
      const std::filesystem::path file(m->substr(10));
      *m =
          "test-data:" +
          (file.is_absolute() ? file : std::filesystem::path(origin).parent_path() / file).string();
    }
    e.model = *m;
  }
  if (auto x = f.optional_quantity("slip_limit", QuantityKind::dimensionless)) {
    f.require(*x > 0.0 && *x < 1.0, "slip_limit", "in (0, 1)", format_number(*x));
    e.slip_limit = *x;
  }
  if (auto mp = f.optional_string("multipass")) {
    f.require(*mp == "true" || *mp == "false", "multipass", "true or false", "\"" + *mp + "\"");
    e.multipass = *mp == "true";
  }
  if (auto eq = f.optional_string("equilibrium")) {
    f.require(*eq == "common" || *eq == "local", "equilibrium", "common or local",
              "\"" + *eq + "\"");
    e.equilibrium = *eq;
  }
  if (auto b = f.optional_string("bulldozing")) {
    f.require(*b == "onset" || *b == "threshold" || *b == "none" || *b == "full", "bulldozing",
              "onset, threshold, none or full", "\"" + *b + "\"");
    e.bulldozing = *b;
  }
  if (auto x = f.optional_quantity("efficiency", QuantityKind::dimensionless)) {
    f.require(*x > 0.0 && *x <= 1.0, "efficiency", "in (0, 1]", format_number(*x));
    e.efficiency = *x;
  }
  if (auto x = f.optional_quantity("speed", QuantityKind::speed)) {
    f.require(*x > 0.0 && *x <= 100.0, "speed", "in (0, 100] m/s", format_number(*x) + " m/s");
    e.speed = *x;
  }
  if (auto x = f.optional_quantity("other_resistance", QuantityKind::dimensionless)) {
    f.require(*x >= 0.0 && *x < 1.0, "other_resistance", "in [0, 1)", format_number(*x));
    e.other_resistance = *x;
  }
  if (auto id = f.optional_string("study")) e.study = *id;
  f.finish();
  return e;
}

// A value of the file, as a dotted key and its node.
struct FileValue {
  std::string key;
  YAML::Node node;
};

// Keys of a vehicle file that are not values of the vehicle: its descriptions, the provenance
// itself, the options it is evaluated with and the chassis's free-text `assumed`.
bool describes(const std::string& key) {
  for (const char* k : {"id", "name", "source", "notes", "provenance", "evaluation"}) {
    if (key == k || key.starts_with(std::string(k) + ".")) return true;
  }
  return key == "chassis.assumed";
}

// Every value of the file (sections recursed; a list, such as the wheel positions, is one
// value), in the file's order, and the sections passed on the way.
void file_values(const YAML::Node& map, const std::string& prefix, std::vector<FileValue>& values,
                 std::vector<std::string>& sections) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) continue;
    const std::string key = prefix.empty() ? it->first.Scalar() : prefix + "." + it->first.Scalar();
    if (describes(key)) continue;
    if (it->second.IsMap()) {
      sections.push_back(key);
      file_values(it->second, key, values, sections);
    } else {
      values.push_back({key, it->second});
    }
  }
}

// A number with its unit, a bare number or a list of them: a value that needs a provenance.
bool is_number(const YAML::Node& node) {
  if (node.IsSequence()) return true;
  if (!node.IsScalar() || node.Scalar().empty()) return false;
  const char c = node.Scalar().front();
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// One entry: `{stated: SOURCE}`, `{derived: HOW}` or `{assumed: WHY}`, or the same as one
// string (`"stated: SOURCE"`).
ProvenanceEntry read_provenance_entry(const Fields& f, const std::string& key,
                                      const YAML::Node& node) {
  const std::string allowed =
      "one of stated: SOURCE, derived: HOW or assumed: WHY (a mapping of one of the three "
      "words to its text)";
  std::string word, text, given;
  if (node.IsMap() && node.size() == 1 && node.begin()->first.IsScalar() &&
      node.begin()->second.IsScalar()) {
    word = node.begin()->first.Scalar();
    text = node.begin()->second.Scalar();
    given = "a mapping of \"" + word + "\"";
  } else if (node.IsScalar()) {
    const std::string& all = node.Scalar();
    const auto colon = all.find(':');
    word = trimmed(all.substr(0, colon));
    if (colon != std::string::npos) text = all.substr(colon + 1);
    given = "\"" + all + "\"";
  } else if (node.IsMap()) {
    given = "a mapping of " + std::to_string(node.size()) + (node.size() == 1 ? " key" : " keys");
  } else {
    given = detail::given(node);
  }
  ProvenanceEntry e;
  e.key = key;
  if (word == "stated") {
    e.kind = ProvenanceKind::stated;
  } else if (word == "derived") {
    e.kind = ProvenanceKind::derived;
  } else if (word == "assumed") {
    e.kind = ProvenanceKind::assumed;
  } else {
    f.fail(key, "must be " + allowed + ", got " + given);
  }
  e.text = trimmed(text);
  if (e.text.empty()) {
    f.fail(key, "must give its " +
                    std::string(e.kind == ProvenanceKind::stated    ? "source"
                                : e.kind == ProvenanceKind::derived ? "derivation"
                                                                    : "reason") +
                    " after \"" + word + ":\", got nothing");
  }
  return e;
}

// The `provenance:` section: an entry for every number of the file (`root`), and none for a
// key the file does not have.
std::vector<ProvenanceEntry> read_provenance(Fields f, const YAML::Node& node,
                                             const YAML::Node& root, const std::string& origin) {
  std::vector<FileValue> values;
  std::vector<std::string> sections;
  file_values(root, "", values, sections);
  std::vector<std::string> keys;
  for (const FileValue& v : values)
    keys.push_back(v.key);
  std::vector<ProvenanceEntry> entries;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    (void)f.node(key);
    const auto value = std::find_if(values.begin(), values.end(),
                                    [&](const FileValue& v) { return v.key == key; });
    if (value == values.end()) {
      if (describes(key)) {
        f.fail(key,
               "is not a value of the vehicle (id, name, source, notes, evaluation and "
               "chassis.assumed need no provenance)");
      }
      if (std::find(sections.begin(), sections.end(), key) != sections.end()) {
        std::string inside;
        for (const std::string& k : keys) {
          if (!k.starts_with(key + ".")) continue;
          if (!inside.empty()) inside += ", ";
          inside += k;
        }
        f.fail(key, "names a section; give an entry for each of its values (" + inside + ")");
      }
      const std::string near = nearest(key, keys);
      f.fail(key, "the file has no value " + key +
                      (near.empty() ? std::string(" (an entry names a key of the file)")
                                    : " (did you mean \"" + near + "\"?)"));
    }
    ProvenanceEntry e = read_provenance_entry(f, key, it->second);
    if (value->node.IsScalar()) e.value = value->node.Scalar();
    entries.push_back(std::move(e));
  }
  for (const FileValue& v : values) {
    if (!is_number(v.node)) continue;
    const bool covered = std::any_of(entries.begin(), entries.end(),
                                     [&](const ProvenanceEntry& e) { return e.key == v.key; });
    if (!covered) {
      const auto mark = v.node.Mark();
      throw InputError(origin + ":" + std::to_string(mark.line >= 0 ? mark.line + 1 : 1) + ": " +
                       v.key +
                       ": has no provenance entry; with a provenance section every number of "
                       "the file says where it comes from: add \"" +
                       v.key + ": {stated: SOURCE}\" (or derived: HOW, or assumed: WHY) to it");
    }
  }
  f.finish();
  return entries;
}

// How the id of a vehicle is found.
enum class IdRule {
  strict,     // `id` is required and must equal the expected id (when one is given)
  file_name,  // the file name is the id; `id` may be left out or differ (a warning)
};

LoadedVehicle read_vehicle(const YAML::Node& root, const std::string& origin,
                           const std::string& expected_id, IdRule rule) {
  Fields f(root, origin, "");
  LoadedVehicle loaded;
  Vehicle& v = loaded.vehicle;
  if (rule == IdRule::strict) {
    v.id = f.string("id");
    if (!expected_id.empty() && v.id != expected_id) {
      f.fail("id", "must equal the file name \"" + expected_id + "\", got \"" + v.id + "\"");
    }
  } else {
    // The file name is the id, so that a copied file is the vehicle of its new name, found
    // under that name in a vehicle directory (docs/vehicles.md).
    const std::optional<std::string> written = f.optional_string("id");
    if (!is_valid_id(expected_id)) {
      if (!written) {
        f.fail("id", "missing, and the file name \"" + expected_id +
                         "\" is not an id (lower-case letters, digits, '-', '_', '.')");
      }
      v.id = *written;
      check_id(v.id, origin + ":" + std::to_string(f.line_of("id")) + ": id");
    } else {
      v.id = expected_id;
      if (written && *written != expected_id) {
        loaded.warnings.push_back(origin + ":" + std::to_string(f.line_of("id")) + ": id: \"" +
                                  *written + "\" differs from the file name; the vehicle is \"" +
                                  expected_id + "\"");
      }
    }
  }
  v.name = f.string("name");
  v.source = f.string("source");
  const std::string body = f.string("gravity");
  if (body == "earth" || body == "mars" || body == "moon") {
    v.body = body;
    v.gravity = body_gravity(body);
  } else {
    try {
      v.gravity = parse_quantity(body, QuantityKind::acceleration, BareNumber::rejected);
    } catch (const InputError& e) {
      f.fail(
          "gravity",
          std::string("must be earth, mars, moon or an acceleration with its unit; ") + e.what());
    }
    f.require(v.gravity > 0.0 && v.gravity < 100.0, "gravity", "in (0, 100) m/s^2",
              format_number(v.gravity) + " m/s^2");
    v.body = "custom";
  }
  v.mass = f.quantity("mass", QuantityKind::mass);
  f.require(v.mass > 0.0, "mass", "positive", format_number(v.mass) + " kg");
  f.require(v.mass >= 1e-3 && v.mass <= 1e7, "mass", "from 1 g to 10,000 t",
            format_number(v.mass) + " kg");
  const std::string locomotion = f.string("locomotion");
  if (locomotion == "wheeled") {
    v.locomotion = Locomotion::wheeled;
    v.wheels = read_wheels(f.section("wheels"), origin, v.wheel_test_data, v.provenance.unknown);
  } else if (locomotion == "tracked") {
    v.locomotion = Locomotion::tracked;
    v.tracks = read_tracks(f.section("tracks"), v.provenance.unknown);
  } else if (locomotion == "legged") {
    v.locomotion = Locomotion::legged;
    v.legs = read_legs(f.section("legs"));
  } else {
    f.fail("locomotion", "must be wheeled, tracked or legged, got \"" + locomotion + "\"");
  }
  if (auto g = f.optional_section("geometry")) v.geometry = read_vehicle_geometry(*g);
  if (f.has("chassis")) {
    if (!v.wheels) f.fail("chassis", "goes with locomotion wheeled only");
    v.chassis = read_chassis(f.section("chassis"), *v.wheels);
  }
  if (auto st = f.optional_section("steering"))
    v.steering = detail::read_steering(*st, v.locomotion);
  if (auto e = f.optional_section("evaluation")) v.evaluation = read_evaluation(*e, origin);
  if (auto notes = f.optional_string("notes")) v.notes = *notes;
  v.provenance.given = f.has("provenance");
  if (v.provenance.given) (void)f.node("provenance");
  // The running gear of the other kinds of locomotion is not allowed beside the chosen one.
  for (const char* other : {"wheels", "tracks", "legs"}) {
    const bool chosen = (v.locomotion == Locomotion::wheeled && std::string(other) == "wheels") ||
                        (v.locomotion == Locomotion::tracked && std::string(other) == "tracks") ||
                        (v.locomotion == Locomotion::legged && std::string(other) == "legs");
    if (!chosen && f.has(other)) {
      f.fail(other, "does not go with locomotion \"" + locomotion + "\"");
    }
  }
  f.finish({"wheels", "tracks", "legs"});
  // Last, when every key is known to be one of the schema's.
  if (v.provenance.given) {
    v.provenance.entries =
        read_provenance(f.section("provenance"), root["provenance"], root, origin);
  }
  return loaded;
}

}  // namespace

namespace detail {

Steering read_steering(Fields f, Locomotion locomotion) {
  Steering s;
  const std::string type = f.string("type");
  if (type == "skid") {
    s.kind = SteeringKind::skid;
  } else if (type == "ackermann") {
    s.kind = SteeringKind::ackermann;
  } else if (type == "four-wheel") {
    s.kind = SteeringKind::four_wheel;
  } else {
    f.fail("type", "must be skid, ackermann or four-wheel, got \"" + type + "\"");
  }
  f.require(s.kind == SteeringKind::skid || locomotion == Locomotion::wheeled, "type",
            "skid for a tracked vehicle", "\"" + type + "\"");
  f.require(locomotion != Locomotion::legged, "type",
            "absent for a legged vehicle (steering is modelled for wheels and tracks)",
            "\"" + type + "\"");
  if (s.kind == SteeringKind::skid) {
    const double mu = f.quantity("lateral_resistance_coefficient", QuantityKind::dimensionless);
    f.require(mu > 0.0 && mu <= 2.0, "lateral_resistance_coefficient", "in (0, 2]",
              format_number(mu));
    s.lateral_resistance_coefficient = mu;
    f.finish();
  } else {
    const double a = f.quantity("max_steer_angle", QuantityKind::angle);
    f.require(a > 0.0 && a < 0.5 * std::numbers::pi, "max_steer_angle", "in (0, 90) deg",
              format_number(a * 180.0 / std::numbers::pi) + " deg");
    s.max_steer_angle = a;
    f.finish();
  }
  return s;
}

}  // namespace detail

double body_gravity(std::string_view body) {
  if (body == "earth") return gravity::earth;
  if (body == "mars") return gravity::mars;
  if (body == "moon") return gravity::moon;
  throw InputError("unknown body \"" + std::string(body) + "\"; allowed: earth, mars, moon");
}

Vehicle parse_vehicle(std::string_view yaml_text, const std::string& origin,
                      const std::string& expected_id) {
  return read_vehicle(detail::load_yaml_text(yaml_text, origin), origin, expected_id,
                      IdRule::strict)
      .vehicle;
}

LoadedVehicle read_vehicle_file(const std::filesystem::path& path) {
  return read_vehicle(detail::load_yaml_file(path), path.string(), path.stem().string(),
                      IdRule::file_name);
}

Vehicle load_vehicle_file(const std::filesystem::path& path) {
  return read_vehicle_file(path).vehicle;
}

std::string edit_vehicle_file(const std::filesystem::path& template_file, const std::string& id,
                              const std::vector<std::pair<std::string, std::string>>& values,
                              const std::string& why) {
  std::string yaml = read_input_file(template_file);
  const std::string origin = template_file.string();
  yaml = detail::set_yaml_value(yaml, "id", id, origin);
  const std::string because = !why.empty()
                                  ? why
                                  : "set for vehicle " + id + " in place of the value of " +
                                        template_file.filename().string();
  for (const auto& [key, value] : values) {
    // The file's one boolean, written as a YAML boolean (`multipass: false`).
    const bool boolean = key == "evaluation.multipass" && (value == "true" || value == "false");
    yaml = detail::set_yaml_value(yaml, key, value, origin, boolean);
    // A value set here is no longer the template's source's: its provenance says so.
    if (describes(key)) continue;
    const YAML::Node provenance = detail::load_yaml_text(yaml, origin)["provenance"];
    if (!provenance.IsMap()) continue;
    const YAML::Node entry = provenance[key];
    if (entry.IsDefined() && entry.IsMap() && entry.size() == 1 &&
        entry.begin()->first.IsScalar()) {
      const std::string kind = "provenance." + key + "." + entry.begin()->first.Scalar();
      yaml = detail::set_yaml_value(yaml, kind, because, origin);
      yaml = detail::rename_yaml_key(yaml, kind, "assumed", origin);
    } else {
      yaml = detail::set_yaml_value(yaml, "provenance." + key, "assumed: " + because, origin);
    }
  }
  (void)parse_vehicle(yaml, id + ".yaml", id);
  return yaml;
}

}  // namespace terramech
