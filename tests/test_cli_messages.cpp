// Messages of bad input that named the wrong thing or the right thing twice (issue 26,
// "Messages and checks"): each through the real executable (TERRAMECH_TEST_CLI runs them
// against another build), exit 2 with one line naming the file, line and key once.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support.hpp"
#include "terramech/error.hpp"
#include "terramech/synthesis/study.hpp"

using Catch::Matchers::Contains;
using test_support::run;
using test_support::TempDir;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = TERRAMECH_SOURCE_DIR;
const std::string kSoils = (kSource / "soils").string();
const std::string kVehicles = (kSource / "vehicles").string();

// Runs the CLI; checks exit 2, nothing on standard output and one line on standard error, and
// returns that line.
std::string error_of(const std::vector<std::string>& args) {
  std::string call;
  for (const auto& a : args)
    call += a + " ";
  INFO("terramech " << call);
  const auto r = run(test_support::cli_under_test(), args);
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  return r.err;
}

std::size_t occurrences(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1))
    ++n;
  return n;
}

std::string shipped(const fs::path& relative) {
  std::ifstream in(kSource / relative);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// `text` with the first `from` replaced by `to` (which must be there).
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

const std::string kSoilHead = R"(id: sand
name: Sand
source: test
density: 1600 kg/m^3
bekker: {n: 1.1, k_c: 0.99 kN/m^(n+1), k_phi: 1528 kN/m^(n+2)}
shear: {cohesion: 1 kPa, friction_angle: 28 deg, shear_deformation_modulus: 1 cm}
)";

std::vector<std::string> wheel_on(const fs::path& soil) {
  return {"wheel",   "--soil", soil.string(), "--diameter", "0.5",
          "--width", "0.2",    "--load",      "1000"};
}

std::vector<std::string> synth(const fs::path& study) {
  return {"synth", study.string(), "--vehicle-dir", kVehicles, "--soil-dir", kSoils};
}

}  // namespace

TEST_CASE("wong_reece c1 and c2 go together: one alone is not an unknown key") {
  TempDir dir;
  const auto c1 = dir.write("sand.yaml", kSoilHead + "wong_reece:\n  c1: 0.4\n");
  const std::string e1 = error_of(wheel_on(c1));
  CHECK_THAT(e1, Contains("sand.yaml:8: wong_reece.c1: must come with wong_reece.c2 (c1 and c2 "
                          "go together, each a number in [0, 1]), got c1 alone"));
  CHECK_THAT(e1, !Contains("unknown key"));
  const auto c2 = dir.write("sand.yaml", kSoilHead + "wong_reece:\n  rebound: 0.1\n  c2: 0.3\n");
  const std::string e2 = error_of(wheel_on(c2));
  CHECK_THAT(e2, Contains("sand.yaml:9: wong_reece.c2: must come with wong_reece.c1"));
  CHECK_THAT(e2, !Contains("unknown key"));
  // A misspelt key is still named as such.
  const auto typo = dir.write("sand.yaml", kSoilHead + "wong_reece:\n  c1: 0.4\n  c3: 0.3\n");
  CHECK_THAT(error_of(wheel_on(typo)), Contains("wong_reece.c1: must come with wong_reece.c2"));
}

TEST_CASE("dimension's errors name dimension, not drive") {
  const std::string tracked = error_of({"dimension", "m113", "--vehicle-dir", kVehicles, "--soil",
                                        "dry-sand-lll", "--soil-dir", kSoils});
  CHECK_THAT(tracked, Contains("terramech: dimension: vehicle \"m113\" is not wheeled"));
  CHECK_THAT(tracked, !Contains("drive"));
  const std::string steps =
      error_of({"dimension", "curiosity", "--vehicle-dir", kVehicles, "--soil", "dry-sand-lll",
                "--soil-dir", kSoils, "--dt", "1e-6"});
  CHECK_THAT(steps, Contains("terramech: dimension: "));
  CHECK_THAT(steps, Contains("steps of 1e-06 s (30 s of driving); at most 200000"));
  CHECK_THAT(steps, !Contains("drive"));
}

TEST_CASE("YAML deeper than yaml-cpp's own limit has the nesting limit's message") {
  TempDir dir;
  // Flow and block nesting, both past the depth where yaml-cpp gives up ("bad file").
  const auto flow = dir.write(
      "sand.yaml", kSoilHead + "deep: " + std::string(600, '[') + std::string(600, ']') + "\n");
  const std::string e1 = error_of(wheel_on(flow));
  CHECK_THAT(e1, Contains("sand.yaml:7: nested deeper than 64 levels"));
  CHECK_THAT(e1, !Contains("bad file"));
  std::string block = kSoilHead;
  for (int k = 0; k < 600; ++k)
    block += std::string(static_cast<std::size_t>(k), ' ') + "k:\n";
  block += std::string(600, ' ') + "v\n";
  const std::string e2 = error_of(wheel_on(dir.write("sand.yaml", block)));
  CHECK_THAT(e2, Contains("nested deeper than 64 levels"));
  CHECK_THAT(e2, !Contains("bad file"));
  // And the limit itself, within what yaml-cpp reads, is unchanged.
  const auto limit = dir.write(
      "sand.yaml", kSoilHead + "deep: " + std::string(100, '[') + std::string(100, ']') + "\n");
  CHECK_THAT(error_of(wheel_on(limit)), Contains("sand.yaml:7: nested deeper than 64 levels"));
}

TEST_CASE("a study's errors give their location once") {
  TempDir dir;
  const std::string study = shipped("examples/studies/lunar-wheel-sizing.yaml");
  const auto check_once = [&](const std::string& from, const std::string& to,
                              const std::string& expected) {
    const auto file = dir.write("study.yaml", edited(study, from, to));
    const std::string e = error_of(synth(file));
    CHECK_THAT(e, Contains(expected));
    CHECK(occurrences(e, "study.yaml") == 1);
  };
  check_once("vehicle: apollo-lrv", "vehicle: [apollo-lrv]",
             "study.yaml:3: vehicle: must be a single value, got a list");
  check_once("vehicle: apollo-lrv", "vehicle: \"\"", "study.yaml:3: vehicle: must not be empty");
  check_once("vehicle: apollo-lrv\n", "", "study.yaml:2: vehicle: missing required key");
  check_once("soils: [lunar-regolith]", "soils: [{id: lunar-regolith}]",
             "study.yaml:4: soils: must be a list of soil ids, got a mapping");
  check_once("slopes: [0 deg, 10 deg]", "slopes: [[0 deg]]",
             "study.yaml:5: slopes: must be a list of angles, got a list");
  // The command line's names for the vehicle and the soil are not the study's.
  check_once("vehicle: apollo-lrv", "vehicle: nosuch",
             "study.yaml:3: vehicle: unknown vehicle \"nosuch\"");
  check_once("soils: [lunar-regolith]", "soils: [nosuch]",
             "study.yaml:4: soils: unknown soil \"nosuch\"");
  // A variable the vehicle does not have is the study's error, at its line.
  check_once("vehicle: apollo-lrv", "vehicle: m113",
             "study.yaml:9: variables.wheels.diameter: vehicle \"m113\" has no such part");
}

TEST_CASE("fit names --data for an error in the data") {
  TempDir dir;
  const std::string head =
      "diameter [mm],width [mm],grouser_count [-],grouser_height [mm],load [N],"
      "gravity [m/s^2],slip [-],drawbar_pull [N],torque [N m],sinkage [mm]\n";
  const auto fit = [&](const fs::path& data, const std::string& model) {
    return error_of({"fit", "--soil", "ding2011-simulant", "--soil-dir", kSoils, "--data",
                     data.string(), "--params", "shear.friction_angle", "--model", model});
  };
  // Drawbar pulls that do not spread: no default measurement error.
  const auto flat = dir.write("flat.csv", head + "314.7,165,0,0,80,9.80665,0.2,5,1,5\n" +
                                              "314.7,165,0,0,80,9.80665,0.3,5,2,6\n");
  const std::string e1 = fit(flat, "wong-reece");
  CHECK_THAT(e1, Contains("terramech: --data "));
  CHECK_THAT(e1, Contains("flat.csv: drawbar_pull: its measured values do not spread"));
  CHECK_THAT(e1, !Contains("--params"));
  // A braked slip, which the Bekker closed form does not take: the file's line.
  const auto braked = dir.write("braked.csv", head + "314.7,165,0,0,80,9.80665,-0.2,5,1,5\n" +
                                                  "314.7,165,0,0,80,9.80665,0.3,6,2,6\n");
  const std::string e2 = fit(braked, "bekker");
  CHECK_THAT(e2, Contains("terramech: --data "));
  CHECK_THAT(e2, Contains("braked.csv:2: slip: must be in [0, 1] with the Bekker closed form, "
                          "got -0.2"));
  CHECK_THAT(e2, !Contains("--params"));
  // An error of the parameters still names --params.
  const auto good = kSource / "tests" / "data" / "ding2011-smooth.csv";
  CHECK_THAT(error_of({"fit", "--soil", "ding2011-simulant", "--soil-dir", kSoils, "--data",
                       good.string(), "--params", "bekker.n,bekker.n"}),
             Contains("--params bekker.n: named twice"));
}

TEST_CASE("a study's limits and bounds have physical ranges") {
  TempDir dir;
  const std::string study = shipped("examples/studies/lunar-wheel-sizing.yaml");
  const auto check = [&](const std::string& from, const std::string& to,
                         const std::string& expected) {
    const std::string e = error_of(synth(dir.write("study.yaml", edited(study, from, to))));
    CHECK_THAT(e, Contains(expected));
  };
  const std::string sinkage = "sinkage: {max: 3 cm}";
  check(sinkage, "max_slope: {min: 2147483648 deg}",
        "study.yaml:12: constraints.max_slope.min: must be in [0, 90) deg, got 2.147e+09 deg");
  check(sinkage, "max_slope: {min: 90 deg}",
        "constraints.max_slope.min: must be in [0, 90) deg, got 90 deg");
  check(sinkage, "sinkage: {max: -3 cm}",
        "study.yaml:12: constraints.sinkage.max: must be in (0, 100] m, got -0.03 m");
  check(sinkage, "sinkage: {max: 0 m}", "constraints.sinkage.max: must be in (0, 100] m, got 0 m");
  check(sinkage, "sinkage: {max: 1 km}",
        "constraints.sinkage.max: must be in (0, 100] m, got 1000 m");
  check(sinkage, "slip: {max: 150 %}", "constraints.slip.max: must be in [0, 1], got 1.5");
  check(sinkage, "sinkage_to_diameter: {max: -0.1}",
        "constraints.sinkage_to_diameter.max: must be in (0, 1], got -0.1");
  check(sinkage, "drawbar_pull: {min: 1e12 N}",
        "constraints.drawbar_pull.min: must be in [-1e+08, 1e+08] N, got 1e+12 N");
  check(sinkage, "lateral_tip_over_angle: {min: -5 deg}",
        "constraints.lateral_tip_over_angle.min: must be in (0, 90) deg, got -5 deg");
  check(sinkage, "wheel_volume: {max: 0 m^3}",
        "constraints.wheel_volume.max: must be in (0, 1e+09] m^3, got 0 m^3");
  check("{min: 0.3 m, max: 1.2 m}", "{min: 0.3 m, max: 150 m}",
        "study.yaml:9: variables.wheels.diameter.max: must be in [0.0001, 100] m, got 150 m");
  check("{min: 0.3 m, max: 1.2 m}", "{min: 1e-9 m, max: 1.2 m}",
        "variables.wheels.diameter.min: must be in [0.0001, 100] m, got 1e-09 m");
  check("wheels.width: {min: 0.1 m, max: 0.5 m}", "wheels.count: {min: 4, max: 5000}",
        "study.yaml:10: variables.wheels.count.max: must be in [1, 1000], got 5000");
  // The limits of the shipped studies are within their ranges.
  for (const auto& entry : fs::directory_iterator(kSource / "examples" / "studies")) {
    INFO(entry.path());
    const auto r = run(test_support::cli_under_test(), synth(entry.path()));
    CHECK(r.status == 0);
  }
}

TEST_CASE("every metric has a range for a requirement's limit") {
  for (const terramech::Metric& m : terramech::metric_table()) {
    INFO(m.name);
    terramech::StudyRange r;
    REQUIRE_NOTHROW(r = terramech::requirement_range(m));
    CHECK(r.min < r.max);
    CHECK(std::isfinite(r.min));
    CHECK(std::isfinite(r.max));
  }
  CHECK_FALSE(terramech::StudyRange{0.0, 1.0, true, false}.contains(0.0));
  CHECK(terramech::StudyRange{0.0, 1.0, true, false}.contains(1.0));
  CHECK_FALSE(terramech::StudyRange{0.0, 1.0, false, true}.contains(1.0));
  CHECK_FALSE(terramech::StudyRange{0.0, 1.0, false, false}.contains(std::nan("")));
  CHECK_THROWS_AS(terramech::variable_range("wheels.spokes"), terramech::InputError);
}
