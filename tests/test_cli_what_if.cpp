// What-if runs of `terramech report` (issue 16): --mass, --gravity and --body replace the
// vehicle file's values, every figure uses them and the output says so; bad values are exit 2
// with one line on stderr and nothing on stdout. A copied vehicle file is the vehicle of its
// file name (docs/vehicles.md), its old id a warning.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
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

test_support::RunResult report(std::vector<std::string> extra) {
  std::vector<std::string> args{"report",        "curiosity",
                                "--vehicle-dir", kSource + "/vehicles",
                                "--soil-dir",    kSource + "/soils",
                                "--soil",        "marssim-sand",
                                "--model",       "bekker"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run(kCli, args);
}

// Curiosity's file (vehicles/curiosity.yaml): 899 kg on Mars, g = 3.71 m/s^2 (NASA Mars fact
// sheet, docs/vehicles.md).
constexpr double kFileMass = 899.0;
constexpr double kMars = 3.71;

}  // namespace

TEST_CASE("report --mass replaces the vehicle file's mass: the weight is exactly m g") {
  const auto base = report({"--format", "json"});
  REQUIRE(base.status == 0);
  CHECK(parse_json(base.out).at("weight").get<double>() == kFileMass * kMars);
  CHECK_FALSE(parse_json(base.out).contains("what_if"));

  for (const auto& [text, kg] : std::vector<std::pair<std::string, double>>{
           {"1200 kg", 1200.0}, {"2 t", 2000.0}, {"1500", 1500.0}}) {
    INFO(text);
    const auto r = report({"--mass", text, "--format", "json"});
    REQUIRE(r.status == 0);
    CHECK(r.err.empty());
    const auto j = parse_json(r.out);
    CHECK(j.at("weight").get<double>() == kg * kMars);
    CHECK(j.at("gravity").get<double>() == kMars);
    CHECK(j.at("what_if").at("mass").at("file").get<double>() == kFileMass);
    CHECK(j.at("what_if").at("mass").at("used").get<double>() == kg);
  }
}

TEST_CASE("report --mass reaches the physics: the slope resistance is W sin(slope)") {
  constexpr double kSlope = 10.0 * std::numbers::pi / 180.0;
  const auto r = report({"--mass", "1200 kg", "--slope", "10", "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  CHECK(j.at("totals").at("gravitational_resistance").get<double>() ==
        Approx(1200.0 * kMars * std::sin(kSlope)).epsilon(1e-12));
}

TEST_CASE("report --body and --gravity replace the vehicle file's gravity") {
  auto r = report({"--body", "moon", "--mass", "1000 kg", "--format", "json"});
  REQUIRE(r.status == 0);
  auto j = parse_json(r.out);
  CHECK(j.at("gravity").get<double>() == 1.62);  // NASA Moon fact sheet
  CHECK(j.at("weight").get<double>() == 1000.0 * 1.62);
  CHECK(j.at("what_if").at("body").at("file").get<std::string>() == "mars");
  CHECK(j.at("what_if").at("body").at("used").get<std::string>() == "moon");
  CHECK(j.at("what_if").at("gravity").at("file").get<double>() == kMars);

  r = report({"--gravity", "9.80665 m/s^2", "--format", "json", "--slope", "0:10:5"});
  REQUIRE(r.status == 0);
  j = parse_json(r.out);
  REQUIRE(j.get_ref<const Json::array_t&>().size() == 3);
  for (const auto& c : j.get_ref<const Json::array_t&>()) {
    CHECK(c.at("gravity").get<double>() == 9.80665);
    CHECK(c.at("weight").get<double>() == kFileMass * 9.80665);
    CHECK(c.at("what_if").at("gravity").at("used").get<double>() == 9.80665);
    CHECK(c.at("what_if").at("body").at("used").get<std::string>() == "custom");
  }
}

TEST_CASE("a what-if report says in its text and in its -o JSON file that it is one") {
  auto r = report({"--mass", "1200 kg"});
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("what-if: mass 1200 kg (file: 899 kg)"));
  CHECK_THAT(r.out, Contains("1200 kg on mars"));
  r = report({});
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, !Contains("what-if"));

  TempDir dir;
  const auto out = dir.path() / "r.json";
  r = report({"--body", "earth", "-o", out.string()});
  REQUIRE(r.status == 0);
  CHECK(r.out.empty());
  const auto j = parse_json(test_support::slurp(out));
  CHECK(j.at("what_if").at("gravity").at("used").get<double>() == 9.80665);
  CHECK(j.at("weight").get<double>() == kFileMass * 9.80665);
}

TEST_CASE("a bad what-if value is exit 2 with one line naming the option") {
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"--mass", "-5 kg"},
                                             {"--mass", "0"},
                                             {"--mass", "3 m"},
                                             {"--mass", "heavy"},
                                             {"--mass", "1e9 kg"},
                                             {"--gravity", "0"},
                                             {"--gravity", "3.71 m"},
                                             {"--gravity", "200 m/s^2"},
                                             {"--body", "pluto"},
                                             {"--body", "moon", "--gravity", "1.62"}}) {
    INFO(args[0] + " " + args[1]);
    const auto r = report(args);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    REQUIRE_FALSE(r.err.empty());
    CHECK(r.err.find('\n') == r.err.size() - 1);
    CHECK_THAT(r.err, Contains(args.size() == 4 ? "--gravity" : args[0]));
  }
}

TEST_CASE("a copied vehicle file is the vehicle of its file name, its old id a warning") {
  TempDir dir;
  const std::string curiosity = test_support::slurp(kSource + "/vehicles/curiosity.yaml");
  REQUIRE(curiosity.rfind("id: curiosity\n", 0) == 0);
  const auto copy = dir.write("heavy.yaml", curiosity);

  // By path: the report is of "heavy", and stderr names the file, the line and the key.
  auto r = run(kCli, {"report", copy.string(), "--soil-dir", kSource + "/soils", "--soil",
                      "marssim-sand", "--model", "bekker", "--format", "json"});
  REQUIRE(r.status == 0);
  CHECK(parse_json(r.out).at("vehicle").get<std::string>() == "heavy");
  CHECK(parse_json(r.out).at("weight").get<double>() == kFileMass * kMars);
  CHECK(r.err ==
        "terramech: warning: " + copy.string() +
            ":1: id: \"curiosity\" differs from the file name; the vehicle is \"heavy\"\n");

  // By id, in a vehicle directory: found under its file name.
  r = run(kCli,
          {"report", "heavy", "--vehicle-dir", dir.path().string(), "--soil-dir",
           kSource + "/soils", "--soil", "marssim-sand", "--model", "bekker", "--format", "json"});
  REQUIRE(r.status == 0);
  CHECK(parse_json(r.out).at("vehicle").get<std::string>() == "heavy");

  // vehicle list names it by its file name; validate counts it valid and shows the warning.
  r = run(kCli, {"vehicle", "list", "--vehicle-dir", dir.path().string(), "--format", "json"});
  REQUIRE(r.status == 0);
  CHECK(parse_json(r.out).at(0).at("id").get<std::string>() == "heavy");
  CHECK_THAT(r.err, Contains("differs from the file name"));
  r = run(kCli, {"vehicle", "validate", "--vehicle-dir", dir.path().string()});
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Contains("warning: " + copy.string() + ":1: id: \"curiosity\" differs"));
  CHECK_THAT(r.out, Contains("1 vehicles in"));
}

TEST_CASE("a vehicle file may leave out its id, and a file name that is not an id needs it") {
  TempDir dir;
  const std::string curiosity = test_support::slurp(kSource + "/vehicles/curiosity.yaml");
  const std::string no_id = curiosity.substr(curiosity.find('\n') + 1);
  const auto copy = dir.write("light.yaml", no_id);
  auto r = run(kCli, {"report", copy.string(), "--soil-dir", kSource + "/soils", "--soil",
                      "marssim-sand", "--model", "bekker", "--format", "json"});
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  CHECK(parse_json(r.out).at("vehicle").get<std::string>() == "light");

  // "Big Rover.yaml" is not an id: the file's id is used, and without one it is an error.
  const auto named = dir.write("Big Rover.yaml", curiosity);
  r = run(kCli, {"report", named.string(), "--soil-dir", kSource + "/soils", "--soil",
                 "marssim-sand", "--model", "bekker", "--format", "json"});
  REQUIRE(r.status == 0);
  CHECK(parse_json(r.out).at("vehicle").get<std::string>() == "curiosity");
  const auto unnamed = dir.write("Big Rover 2.yaml", no_id);
  r = run(kCli, {"report", unnamed.string(), "--soil-dir", kSource + "/soils", "--soil",
                 "marssim-sand", "--model", "bekker"});
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Contains(unnamed.string() + ":1: id: missing"));
  CHECK(r.err.find('\n') == r.err.size() - 1);
}
