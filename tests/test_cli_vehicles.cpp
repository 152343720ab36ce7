// The vehicle library through the real executable (issue 34): every shipped vehicle validates
// with a provenance, `vehicle show` and the report print the derived and assumed values as
// warnings, and `report perseverance` takes its loads from the pivots of JPL's URDF.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "support.hpp"

using Catch::Matchers::Contains;
using test_support::Json;
using test_support::parse_json;
using test_support::run;
using test_support::TempDir;

namespace {

const std::string kCli = TERRAMECH_CLI;
const std::string kSource = TERRAMECH_SOURCE_DIR;

test_support::RunResult cli(std::vector<std::string> args) {
  args.insert(args.end(), {"--vehicle-dir", kSource + "/vehicles"});
  if (args.front() == "report") args.insert(args.end(), {"--soil-dir", kSource + "/soils"});
  return run(kCli, args);
}

bool has_warning(const Json& c, const std::string& text) {
  const auto& w = c.at("warnings").get_ref<const Json::array_t&>();
  return std::any_of(w.begin(), w.end(), [&](const Json& s) {
    return s.get<std::string>().find(text) != std::string::npos;
  });
}

}  // namespace

TEST_CASE("vehicle validate passes on the shipped vehicles, each with its provenance") {
  const auto r = run(kCli, {"vehicle", "validate", kSource + "/vehicles"});
  INFO(r.out << r.err);
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Contains("8 vehicles in " + kSource + "/vehicles are valid"));
  CHECK_THAT(r.out, !Contains("warning"));  // no file lacks its provenance
  // A file without one is valid, and validate says what it lacks.
  TempDir dir;
  const auto bare = dir.write("bare.yaml",
                              "name: B\nsource: s\ngravity: mars\nmass: 10 kg\nlocomotion: "
                              "wheeled\nwheels: {count: 4, diameter: 0.2 m, width: 0.1 m}\n");
  const auto b = run(kCli, {"vehicle", "validate", bare.string()});
  CHECK(b.status == 0);
  CHECK_THAT(b.out, Contains("warning: " + bare.string() + ": no provenance section"));
  // A bad entry is invalid, in one line naming the file, line and key.
  std::string text = test_support::slurp(kSource + "/vehicles/lunokhod-2.yaml");
  const std::string entry = "  wheels.width:\n    stated:";
  REQUIRE(text.find(entry) != std::string::npos);
  text.replace(text.find(entry), entry.size(), "  wheels.width:\n    guessed:");
  const auto bad = dir.write("bad.yaml", text);
  const auto v = run(kCli, {"vehicle", "validate", bad.string()});
  CHECK(v.status == 1);
  CHECK_THAT(v.out, Contains("bad.yaml:") &&
                        Contains(": provenance.wheels.width: must be one of stated: SOURCE, "
                                 "derived: HOW or assumed: WHY"));
}

TEST_CASE("vehicle show lists the provenance and warns of the derived and assumed values") {
  const auto r = cli({"vehicle", "show", "perseverance"});
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("  grousers   48 of no given height"));
  CHECK_THAT(r.out, Contains("    mass: stated: Astronomy Now"));
  CHECK_THAT(r.out, Contains("\nwarning: wheels.width = 33 cm is derived: not published."));
  CHECK_THAT(r.out, Contains("\nwarning: wheels.grousers.height is not given"));
  CHECK_THAT(r.out, !Contains("warning: mass"));
  const auto c = cli({"vehicle", "show", "curiosity"});
  CHECK_THAT(c.out, Contains("\nwarning: chassis.bogie_pivot = -0.55 m is assumed: no source"));
  const auto j = parse_json(cli({"vehicle", "show", "perseverance", "--format", "json"}).out);
  CHECK(j.at("provenance").at("chassis.rocker_pivot").contains("derived"));
  CHECK(j.at("wheels").at("grousers").at("height").is_null());
  CHECK(j.at("chassis").at("rocker_pivot").get<double>() == 0.249);
}

TEST_CASE("report perseverance takes the rocker-bogie loads from its URDF pivots") {
  // Hand calculation, from JPL's m2020-urdf-models (commit c422fc6d, rover/m2020.urdf, the
  // joint origins quoted in ../shared/reference/vehicles.md; x forward): the front wheel
  // (LF_STEER) 0.881 m ahead of the rocker pivot (LEFT_DIFFERENTIAL), the bogie pivot
  // (LEFT_BOGIE) 0.754 m behind it; the middle wheel (LM_DRIVE) 0.44998 m ahead of the bogie
  // pivot, the rear (LR_STEER) 0.625 m behind it. A side's load S at the rocker pivot:
  //   front  = S 0.754/(0.881 + 0.754)                          = 0.46116 S
  //   middle = S 0.881/1.635 x 0.625/(0.44998 + 0.625)          = 0.31328 S
  //   rear   = S 0.881/1.635 x 0.44998/1.07498                  = 0.22555 S
  // (vehicles.md: 0.461/0.313/0.226). On level ground S = 1025 kg x 3.71 m/s^2 / 2 = 1901.375 N:
  // 876.84 N, 595.67 N and 428.86 N.
  const auto r = cli({"report", "perseverance", "--soil", "marssim-sand", "--format", "json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  const double expected[] = {876.84, 595.67, 428.86};
  const auto& elements = j.at("elements").get_ref<const Json::array_t&>();
  REQUIRE(elements.size() == 6);
  for (const auto& e : elements) {
    const int axle = e.at("axle").get<int>();
    INFO("axle " << axle << " rut " << e.at("rut").get<int>());
    CHECK(e.at("normal_load").get<double>() ==
          Approx(expected[static_cast<std::size_t>(axle)]).margin(0.01));
  }
  CHECK(has_warning(j,
                    "rocker-bogie loads are the lever-arm shares of its pivots, "
                    "front/middle/rear 0.461/0.313/0.226 of a side"));
  // The derived and assumed values, and the grousers left out, are the report's warnings.
  CHECK(has_warning(j, "chassis.rocker_pivot = 0.249 m is derived: m2020.urdf"));
  CHECK(has_warning(j, "wheels.width = 33 cm is derived"));
  CHECK(has_warning(j, "wheels.grousers.height is not given"));
  CHECK_FALSE(has_warning(j, "wheels.diameter"));  // stated
  CHECK(j.at("valid").get<bool>());
  const auto text = cli({"report", "perseverance", "--soil", "marssim-sand"});
  REQUIRE(text.status == 0);
  CHECK_THAT(text.out, Contains("48 grousers of no given height (modelled smooth)"));
  CHECK_THAT(text.out, Contains("\nWarning: chassis.bogie_pivot = -0.505 m is derived"));
}

TEST_CASE("the LRV turns on the radius its steering limit was derived from") {
  // vehicles/apollo-lrv.yaml derives max_steer_angle 28.3 deg from the 10 ft turning radius
  // (Apollo Moonships p. 81) with the model's R = L/(2 tan d) + B/2: back to 10 ft to 0.1 %.
  const auto r = cli({"report", "apollo-lrv", "--soil", "lunar-regolith", "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  CHECK(j.at("steering").at("type").get<std::string>() == "four-wheel");
  CHECK(j.at("steering").at("turning_radius").get<double>() == Approx(10 * 0.3048).epsilon(1e-3));
  CHECK(has_warning(j, "steering.max_steer_angle = 28.3 deg is derived"));
  CHECK(has_warning(j, "mass = 700 kg is derived"));
}
