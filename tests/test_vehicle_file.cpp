// Vehicle files: the strict loader and its errors.
#include <catch2/catch.hpp>

#include <string>

#include "support.hpp"
#include "terramech/error.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

using Catch::Matchers::Contains;
using terramech::load_vehicle_file;
using test_support::TempDir;

namespace {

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
  driven: 6
  grousers: {count: 31, height: 7 mm}
  per_rut: 3
geometry:
  wheelbase: 1.4 m
  track_width: 1.2 m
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

}  // namespace

TEST_CASE("a wheeled vehicle file loads in SI units") {
  TempDir dir;
  const auto v = load_vehicle_file(dir.write("rover.yaml", kRover));
  CHECK(v.gravity == 3.71);
  CHECK(v.mass == 180.0);
  REQUIRE(v.wheels.has_value());
  CHECK(v.wheels->count == 6);
  CHECK(v.wheels->diameter == Approx(0.26));
  CHECK(v.wheels->grousers.count == 31);
  CHECK(v.wheels->grousers.height == Approx(0.007));
  CHECK(v.wheels->per_rut == 3);
  CHECK(*v.geometry.wheelbase == 1.4);
  CHECK_FALSE(v.geometry.cg_height.has_value());
  CHECK(terramech::weight(v) == Approx(180 * 3.71));
}

TEST_CASE("tracked and legged vehicles load, and a custom gravity") {
  TempDir dir;
  const auto t = load_vehicle_file(dir.write("t.yaml", R"(id: t
name: T
source: test
gravity: 9.81 m/s^2
mass: 10 t
locomotion: tracked
tracks: {count: 2, contact_length: 2.67 m, width: 38 cm}
)"));
  CHECK(t.gravity == 9.81);
  CHECK(t.body == "custom");
  CHECK(t.mass == 10000.0);
  CHECK(t.tracks->contact_length == 2.67);
  const auto l = load_vehicle_file(dir.write("l.yaml", R"(id: l
name: L
source: test
gravity: earth
mass: 22 kg
locomotion: legged
legs: {count: 4, in_stance: 2, foot: {diameter: 11.8 cm}, stride: 30 cm}
)"));
  CHECK(l.legs->foot_diameter.value() == Approx(0.118));
  CHECK(l.legs->in_stance == 2);
}

TEST_CASE("bad vehicle files name the file, line and key") {
  CHECK_THAT(error_of(replace(kRover, "wheeled", "wheelie")),
             Contains("rover.yaml:6: locomotion: must be wheeled, tracked or legged"));
  CHECK_THAT(error_of(replace(kRover, "driven: 6", "driven: 7")),
             Contains("rover.yaml:11: wheels.driven: must be at most count (6), got 7"));
  CHECK_THAT(error_of(replace(kRover, "per_rut: 3", "per_rut: 4")),
             Contains("wheels.per_rut: must be a divisor of count (6), got 4"));
  CHECK_THAT(error_of(replace(kRover, "gravity: mars", "gravity: jupiter")),
             Contains("gravity: must be earth, mars, moon or an acceleration"));
  CHECK_THAT(error_of(replace(kRover, "180 kg", "180")),
             Contains("mass:") && Contains("has no unit"));
  CHECK_THAT(error_of(replace(kRover, "count: 31", "count: 0")),
             Contains("wheels.grousers.count: must be positive when height is positive"));
  CHECK_THAT(error_of(replace(kRover, "track_width", "trackwidth")),
             Contains("geometry.trackwidth: unknown key") &&
                 Contains("did you mean \"geometry.track_width\""));
  CHECK_THAT(error_of(kRover + "tracks: {count: 2, contact_length: 1 m, width: 1 m}\n"),
             Contains("tracks: does not go with locomotion \"wheeled\""));
  CHECK_THAT(error_of(replace(kRover, "count: 6", "count: six")),
             Contains("wheels.count: must be a whole number, got \"six\""));
  CHECK_THAT(error_of(replace(kRover, "26 cm", "-26 cm")),
             Contains("wheels.diameter: must be a positive length"));
}

TEST_CASE("an evaluation section gives the options the vehicle is evaluated with") {
  TempDir dir;
  const std::string text =
      kRover +
      "evaluation:\n  study: s\n  model: bekker\n  slip_limit: 0.5\n  multipass: false\n"
      "  equilibrium: local\n  bulldozing: none\n  efficiency: 0.8\n  speed: 20 cm/s\n"
      "  other_resistance: 0.05\n";
  const terramech::Vehicle v = load_vehicle_file(dir.write("rover.yaml", text));
  REQUIRE(v.evaluation);
  CHECK(v.evaluation->study == "s");
  CHECK(v.evaluation->model == "bekker");
  CHECK(v.evaluation->slip_limit == 0.5);
  CHECK(v.evaluation->multipass == false);
  CHECK(v.evaluation->equilibrium == "local");
  CHECK(v.evaluation->bulldozing == "none");
  CHECK(v.evaluation->efficiency == 0.8);
  CHECK(*v.evaluation->speed == Approx(0.2).epsilon(1e-15));
  CHECK(v.evaluation->other_resistance == 0.05);
  CHECK_FALSE(load_vehicle_file(dir.write("rover.yaml", kRover)).evaluation);
  CHECK_THAT(error_of(kRover + "evaluation:\n  slip_limit: 1.5\n"),
             Contains("rover.yaml:18: evaluation.slip_limit: must be in (0, 1), got 1.5"));
  CHECK_THAT(error_of(kRover + "evaluation:\n  model: newton\n"),
             Contains("evaluation.model: must be bekker, wong-reece or test-data:FILE.csv"));
  CHECK_THAT(error_of(kRover + "evaluation:\n  sped: 1 m/s\n"), Contains("evaluation.sped"));
}

TEST_CASE("a vehicle file edited keeps what it does not set, and validates") {
  TempDir dir;
  const auto file = dir.write("rover.yaml", "# the template's comment\n" + kRover);
  const std::string yaml = terramech::edit_vehicle_file(
      file, "rover-2", {{"wheels.diameter", "30 cm"}, {"evaluation.model", "bekker"}});
  CHECK_THAT(yaml, Contains("# the template's comment"));
  CHECK_THAT(yaml, Contains("width: 16 cm"));
  const terramech::Vehicle v = terramech::parse_vehicle(yaml, "rover-2.yaml", "rover-2");
  CHECK(v.id == "rover-2");
  CHECK(v.wheels->diameter == Approx(0.3).epsilon(1e-15));
  CHECK(v.wheels->width == Approx(0.16).epsilon(1e-15));
  REQUIRE(v.evaluation);
  CHECK(v.evaluation->model == "bekker");
  CHECK_THROWS_WITH(terramech::edit_vehicle_file(file, "rover-2", {{"wheels.diameter", "-1 m"}}),
                    Contains("wheels.diameter"));
}
