// Where a vehicle file's values come from (vehicle/provenance.hpp, the `provenance:` section of
// docs/vehicles.md): the loader's checks and errors, the warnings, edited files, the shipped
// vehicles, and Perseverance's rocker-bogie loads from its pivots.
#include <catch2/catch.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "support.hpp"
#include "terramech/error.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/vehicle/provenance.hpp"
#include "terramech/vehicle/vehicle_file.hpp"
#include "terramech/vehicle/vehicle_json.hpp"

using Catch::Matchers::Contains;
using terramech::load_vehicle_file;
using terramech::ProvenanceKind;
using test_support::TempDir;

namespace fs = std::filesystem;

namespace {

const std::string kSource = TERRAMECH_SOURCE_DIR;

const std::string kRover = R"(id: rover
name: Test rover
source: none, a test
gravity: mars
mass: 180 kg
locomotion: wheeled
wheels:
  count: 6
  diameter: 26 cm
  width: 16 cm
  grousers: {count: 31, height: 7 mm}
  per_rut: 3
geometry:
  wheelbase: 1.4 m
provenance:
  mass: {stated: "a test, p. 1"}
  wheels.count:
    stated: a test
  wheels.diameter: "derived: twice the 13 cm radius"
  wheels.width: {assumed: no source gives it}
  wheels.grousers.count: {stated: a test}
  wheels.grousers.height: {stated: a test}
  wheels.per_rut: {derived: two lines of three}
  geometry.wheelbase: {assumed: a guess}
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string error_of(const std::string& contents) {
  TempDir dir;
  try {
    (void)load_vehicle_file(dir.write("rover.yaml", contents));
  } catch (const terramech::InputError& e) {
    return e.what();
  }
  FAIL("no error for:\n" << contents);
  return {};
}

// A number of a vehicle file, written with or without its unit, or a list of them: what the
// provenance must cover. Read here from the YAML itself, not through the loader.
bool is_number(const YAML::Node& n) {
  if (n.IsSequence()) return true;
  if (!n.IsScalar() || n.Scalar().empty()) return false;
  const char c = n.Scalar().front();
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

void numeric_keys(const YAML::Node& map, const std::string& prefix, std::vector<std::string>& out) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = prefix.empty() ? it->first.Scalar() : prefix + "." + it->first.Scalar();
    if (prefix.empty() && (key == "evaluation" || key == "provenance")) continue;
    if (it->second.IsMap()) {
      numeric_keys(it->second, key, out);
    } else if (is_number(it->second)) {
      out.push_back(key);
    }
  }
}

}  // namespace

TEST_CASE("a provenance section is read into the vehicle, in the file's order") {
  TempDir dir;
  const auto v = load_vehicle_file(dir.write("rover.yaml", kRover));
  REQUIRE(v.provenance.given);
  REQUIRE(v.provenance.entries.size() == 8);
  const auto& mass = v.provenance.entries[0];
  CHECK(mass.key == "mass");
  CHECK(mass.kind == ProvenanceKind::stated);
  CHECK(mass.text == "a test, p. 1");
  CHECK(mass.value == "180 kg");
  // The one-string form reads as the mapping.
  const auto& diameter = v.provenance.entries[2];
  CHECK(diameter.kind == ProvenanceKind::derived);
  CHECK(diameter.text == "twice the 13 cm radius");
  CHECK(v.provenance.entries[3].kind == ProvenanceKind::assumed);
  // The JSON has the map.
  const auto j = terramech::vehicle_json(v);
  CHECK(j.at("provenance").at("wheels.width").at("assumed").get<std::string>() ==
        "no source gives it");
}

TEST_CASE("derived and assumed values are warnings, stated ones are not") {
  TempDir dir;
  const auto v = load_vehicle_file(dir.write("rover.yaml", kRover));
  const auto w = terramech::provenance_warnings(v);
  REQUIRE(w.size() == 4);
  CHECK(w[0] == "wheels.diameter = 26 cm is derived: twice the 13 cm radius");
  CHECK(w[1] == "wheels.width = 16 cm is assumed: no source gives it");
  CHECK(w[2] == "wheels.per_rut = 3 is derived: two lines of three");
  CHECK(w[3] == "geometry.wheelbase = 1.4 m is assumed: a guess");
  // The older free text of the chassis is a warning too.
  const auto c = load_vehicle_file(
      dir.write("c.yaml", kRover + "chassis: {suspension: rigid, assumed: the wheel positions}\n"));
  CHECK(terramech::provenance_warnings(c).back() == "chassis values assumed: the wheel positions");
}

TEST_CASE("a file without a provenance section still loads, with nothing to warn of") {
  TempDir dir;
  const auto v =
      load_vehicle_file(dir.write("rover.yaml", kRover.substr(0, kRover.find("provenance:"))));
  CHECK_FALSE(v.provenance.given);
  CHECK(v.provenance.entries.empty());
  CHECK(terramech::provenance_warnings(v).empty());
  CHECK(terramech::vehicle_json(v).at("provenance").is_null());
}

TEST_CASE("grousers given by count alone are a smooth wheel, and the warning says so") {
  TempDir dir;
  const std::string text = replace(replace(kRover, "{count: 31, height: 7 mm}", "{count: 48}"),
                                   "  wheels.grousers.height: {stated: a test}\n", "");
  const auto v = load_vehicle_file(dir.write("rover.yaml", text));
  CHECK(v.wheels->grousers.count == 48);
  CHECK(v.wheels->grousers.height == 0.0);
  CHECK(v.provenance.unknown == std::vector<std::string>{"wheels.grousers.height"});
  CHECK(terramech::vehicle_json(v).at("wheels").at("grousers").at("height").is_null());
  CHECK_THAT(terramech::provenance_warnings(v).back(),
             Contains("wheels.grousers.height is not given") &&
                 Contains("the 48 grousers are left out of the models") &&
                 Contains("take the wheel as smooth"));
  // The height is the models' 0: the same figures as a smooth wheel.
  const auto smooth = load_vehicle_file(
      dir.write("smooth.yaml", replace(replace(text, "  grousers: {count: 48}\n", ""),
                                       "  wheels.grousers.count: {stated: a test}\n", "")));
  const auto soil = terramech::load_soil_file(kSource + "/soils/marssim-sand.yaml");
  terramech::PerformanceOptions o;
  o.model = terramech::WheelModel::bekker;
  const auto a = terramech::evaluate_vehicle(v, soil, o);
  const auto b = terramech::evaluate_vehicle(smooth, soil, o);
  CHECK(a.totals.drawbar_pull == b.totals.drawbar_pull);
  CHECK(a.elements.front().sinkage == b.elements.front().sinkage);
  // Every report carries the warning.
  CHECK(std::find_if(a.warnings.begin(), a.warnings.end(), [](const std::string& s) {
          return s.starts_with("wheels.grousers.height is not given");
        }) != a.warnings.end());
}

TEST_CASE("bad provenance entries name the file, line and key in one line") {
  CHECK_THAT(error_of(replace(kRover, "{assumed: no source gives it}", "{guessed: a guess}")),
             Contains("rover.yaml:20: provenance.wheels.width: must be one of stated: SOURCE, "
                      "derived: HOW or assumed: WHY") &&
                 Contains("got a mapping of \"guessed\""));
  CHECK_THAT(error_of(replace(kRover, "{assumed: no source gives it}", "{assumed: \"\"}")),
             Contains("provenance.wheels.width: must give its reason after \"assumed:\", got "
                      "nothing"));
  CHECK_THAT(error_of(replace(kRover, "\"derived: twice the 13 cm radius\"", "derived")),
             Contains("provenance.wheels.diameter: must give its derivation"));
  CHECK_THAT(error_of(replace(kRover, "\"derived: twice the 13 cm radius\"", "twice the radius")),
             Contains("provenance.wheels.diameter: must be one of") &&
                 Contains("got \"twice the radius\""));
  CHECK_THAT(
      error_of(replace(kRover, "{assumed: no source gives it}", "{stated: a, assumed: b}")),
      Contains("provenance.wheels.width: must be one of") && Contains("a mapping of 2 keys"));
  CHECK_THAT(error_of(replace(kRover, "{assumed: no source gives it}", "[stated, a]")),
             Contains("provenance.wheels.width: must be one of") && Contains("got a list"));
  // An entry for a key the file does not have, with the nearest one suggested.
  CHECK_THAT(error_of(replace(kRover, "  wheels.width:", "  wheels.widht:")),
             Contains("provenance.wheels.widht: the file has no value wheels.widht (did you mean "
                      "\"wheels.width\"?)"));
  CHECK_THAT(error_of(kRover + "  geometry.cg_height: {assumed: 1 m}\n"),
             Contains("provenance.geometry.cg_height: the file has no value geometry.cg_height"));
  // A section, a description of the file, the free text.
  CHECK_THAT(error_of(kRover + "  wheels.grousers: {stated: a test}\n"),
             Contains("provenance.wheels.grousers: names a section; give an entry for each of "
                      "its values (wheels.grousers.count, wheels.grousers.height)"));
  CHECK_THAT(error_of(kRover + "  name: {stated: a test}\n"),
             Contains("provenance.name: is not a value of the vehicle"));
  // A number without an entry, at its own line.
  CHECK_THAT(
      error_of(replace(kRover, "  geometry.wheelbase: {assumed: a guess}\n", "")),
      Contains("rover.yaml:14: geometry.wheelbase: has no provenance entry") &&
          Contains(
              "add \"geometry.wheelbase: {stated: SOURCE}\" (or derived: HOW, or assumed: WHY)"));
  CHECK_THAT(error_of(kRover.substr(0, kRover.find("provenance:")) + "provenance: 3\n"),
             Contains("rover.yaml:15: provenance: must be a mapping of keys to values"));
  // Every message is one line.
  for (const std::string& e :
       {error_of(replace(kRover, "{assumed: no source gives it}", "{guessed: a guess}")),
        error_of(replace(kRover, "  geometry.wheelbase: {assumed: a guess}\n", ""))}) {
    CHECK(e.find('\n') == std::string::npos);
  }
}

TEST_CASE("a non-numeric value may have an entry but needs none") {
  TempDir dir;
  const std::string text =
      replace(kRover, "locomotion: wheeled\n",
              "locomotion: wheeled\nsteering: {type: ackermann, max_steer_angle: 30 deg}\n") +
      "  steering.type: {stated: a test}\n";
  CHECK_THAT(error_of(text), Contains("steering.max_steer_angle: has no provenance entry"));
  const auto v = load_vehicle_file(
      dir.write("rover.yaml", text + "  steering.max_steer_angle: {assumed: a test}\n"));
  CHECK(v.provenance.entries.size() == 10);
}

TEST_CASE("an edited vehicle file says its edited values are assumed") {
  TempDir dir;
  const auto file = dir.write("rover.yaml", kRover);
  const std::string yaml = terramech::edit_vehicle_file(file, "rover-2",
                                                        {{"wheels.diameter", "0.3 m"},
                                                         {"wheels.width", "0.2 m"},
                                                         {"mass", "200 kg"},
                                                         {"geometry.cg_height", "0.5 m"},
                                                         {"evaluation.model", "bekker"}},
                                                        "the design of study s");
  const auto v = terramech::parse_vehicle(yaml, "rover-2.yaml", "rover-2");
  const auto kind_of = [&](const std::string& key) {
    const auto it = std::find_if(v.provenance.entries.begin(), v.provenance.entries.end(),
                                 [&](const auto& e) { return e.key == key; });
    REQUIRE(it != v.provenance.entries.end());
    return std::pair(it->kind, it->text);
  };
  // A one-string entry, a mapping entry, a new key: each now assumed, for the one reason.
  for (const char* key : {"wheels.diameter", "wheels.width", "mass", "geometry.cg_height"}) {
    INFO(key);
    CHECK(kind_of(key) == std::pair(ProvenanceKind::assumed, std::string("the design of study s")));
  }
  CHECK(kind_of("wheels.count").first == ProvenanceKind::stated);  // not edited
  CHECK(v.provenance.entries.size() == 9);                         // no entry for evaluation
  // The default reason names the vehicle and the template.
  const auto plain = terramech::parse_vehicle(
      terramech::edit_vehicle_file(file, "rover-3", {{"wheels.width", "0.2 m"}}), "rover-3.yaml",
      "rover-3");
  CHECK(terramech::provenance_warnings(plain)[1] ==
        "wheels.width = 0.2 m is assumed: set for vehicle rover-3 in place of the value of "
        "rover.yaml");
}

TEST_CASE("every numeric key of every shipped vehicle has a provenance") {
  // The numbers are found from the YAML itself; each must have an entry, stated (naming its
  // source among the file's), derived or assumed, with its text.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kSource + "/vehicles")) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path());
    ++files;
    const YAML::Node root = YAML::LoadFile(entry.path().string());
    const YAML::Node provenance = root["provenance"];
    REQUIRE(provenance.IsMap());
    std::vector<std::string> keys;
    numeric_keys(root, "", keys);
    CHECK(keys.size() >= 4);
    const auto v = load_vehicle_file(entry.path());
    for (const std::string& key : keys) {
      INFO(key);
      const YAML::Node e = provenance[key];
      REQUIRE(e.IsDefined());
      REQUIRE(e.IsMap());
      REQUIRE(e.size() == 1);
      const std::string kind = e.begin()->first.Scalar();
      CHECK((kind == "stated" || kind == "derived" || kind == "assumed"));
      CHECK(e.begin()->second.Scalar().size() > 8);
      CHECK(std::any_of(v.provenance.entries.begin(), v.provenance.entries.end(),
                        [&](const auto& p) { return p.key == key; }));
    }
    CHECK((!v.chassis || v.chassis->assumed.empty()));  // migrated to provenance
  }
  CHECK(files == 8);
}

TEST_CASE("Perseverance's report loads are the lever-arm shares of its URDF pivots") {
  // Hand calculation from JPL's m2020-urdf-models (commit c422fc6d, rover/m2020.urdf; the
  // joints as quoted in ../shared/reference/vehicles.md), frame Body_Chassis x forward:
  //   rocker pivot LEFT_DIFFERENTIAL x = 0.30402; front wheel LF_STEER 0.881 ahead of it;
  //   bogie pivot LEFT_BOGIE 0.754 behind it; middle wheel LM_DRIVE 0.44998 ahead of the bogie
  //   pivot, rear wheel LR_STEER 0.625 behind it.
  // With a side's load S acting vertically at the rocker pivot (no CG height is known):
  //   rocker: N_f = S L_b/(L_f + L_b) = S 0.754/1.635 = 0.46116 S, the bogie pivot 0.53884 S;
  //   bogie:  N_m = 0.53884 S 0.625/1.07498 = 0.31328 S, N_r = 0.53884 S 0.44998/1.07498 =
  //           0.22555 S,
  // the 0.461/0.313/0.226 of vehicles.md. Level ground: S = 1025 kg 3.71 m/s^2 / 2 = 1901.375 N.
  const auto v = load_vehicle_file(kSource + "/vehicles/perseverance.yaml");
  const auto soil = terramech::load_soil_file(kSource + "/soils/marssim-sand.yaml");
  terramech::PerformanceOptions o;
  o.model = terramech::WheelModel::bekker;
  const auto p = terramech::evaluate_vehicle(v, soil, o);
  REQUIRE(p.elements.size() == 6);
  const double side = 0.5 * 1025.0 * 3.71;
  const double shares[] = {0.754 / 1.635, (0.881 / 1.635) * (0.625 / 1.07498),
                           (0.881 / 1.635) * (0.44998 / 1.07498)};
  CHECK(shares[0] == Approx(0.461).margin(5e-4));
  CHECK(shares[1] == Approx(0.313).margin(5e-4));
  CHECK(shares[2] == Approx(0.226).margin(5e-4));
  for (const auto& e : p.elements) {
    INFO("axle " << e.axle << ", rut " << e.rut);
    CHECK(e.normal_load == Approx(shares[e.axle] * side).epsilon(1e-9));
  }
  // On a slope without a CG height the shares stay, of the normal load W cos(theta).
  o.slope = 0.2;
  const auto q = terramech::evaluate_vehicle(v, soil, o);
  for (const auto& e : q.elements)
    CHECK(e.normal_load == Approx(shares[e.axle] * side * std::cos(0.2)).epsilon(1e-9));
  const auto has = [&](const std::string& text) {
    return std::any_of(p.warnings.begin(), p.warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
  };
  CHECK(
      has("rocker-bogie loads are the lever-arm shares of its pivots, front/middle/rear "
          "0.461/0.313/0.226 of a side"));
  CHECK(has("chassis.bogie_pivot = -0.505 m is derived: m2020.urdf LEFT_BOGIE"));
  CHECK(has("wheels.width = 33 cm is derived"));
  CHECK_FALSE(has("mass = 1025 kg"));  // stated
}

TEST_CASE("Curiosity keeps its assumed pivots: a third of a side on each wheel") {
  const auto v = load_vehicle_file(kSource + "/vehicles/curiosity.yaml");
  const auto soil = terramech::load_soil_file(kSource + "/soils/marssim-sand.yaml");
  terramech::PerformanceOptions o;
  o.model = terramech::WheelModel::bekker;
  const auto p = terramech::evaluate_vehicle(v, soil, o);
  for (const auto& e : p.elements)
    CHECK(e.normal_load == Approx(899.0 * 3.71 / 6.0).epsilon(1e-12));
  CHECK(std::find(p.warnings.begin(), p.warnings.end(),
                  "rocker-bogie loads are the lever-arm shares of its pivots, front/middle/rear "
                  "0.333/0.333/0.333 of a side (the vehicle file gives no cg_height for load "
                  "transfer)") != p.warnings.end());
  CHECK(std::any_of(p.warnings.begin(), p.warnings.end(), [](const std::string& w) {
    return w.starts_with("chassis.rocker_pivot = 0 m is assumed: no source gives");
  }));
}
