// `--model test-data:FILE` through the real executable (issue 12 part 1): the wheel calculator
// returns the measured values of Ding et al. 2011 (tests/data/ding2011-smooth.csv) at the
// measured slips and refuses slips outside them; the report, drive and synth take the model; a
// vehicle file can name its wheels' tests; a wheel that is not the tested one exits 2.
#include <catch2/catch.hpp>

#include <fstream>

#include "support.hpp"

using Catch::Matchers::Contains;
using test_support::Json;
using test_support::parse_json;
using test_support::run;
using test_support::with_data;

namespace {

const std::string kCli = TERRAMECH_CLI;
const std::string kSource = TERRAMECH_SOURCE_DIR;
const std::string kDing = kSource + "/tests/data/ding2011-smooth.csv";
const std::string kCuriosityTests = kSource + "/examples/test-data/curiosity-wheel-generated.csv";

std::vector<std::string> with_soils(std::vector<std::string> args) {
  args.push_back("--soil-dir");
  args.push_back(kSource + "/soils");
  return args;
}

void expect_one_line_error(const test_support::RunResult& r, const std::string& text) {
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Contains(text));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

}  // namespace

TEST_CASE("wheel --model test-data: the measured values at the measured slips") {
  // Ding et al. 2011, Fig. 9, at 80 N: slip 0.2 gives DP 14.5 N, T 4.2 N m, z 7.5 mm.
  const auto r =
      run(kCli, with_soils({"wheel", "--soil", "ding2011-simulant", "--diameter", "314.7 mm",
                            "--width", "165 mm", "--load", "80 N", "--slip", "0.2", "--model",
                            "test-data:" + kDing, "--format", "json"}));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  CHECK(j.at("model").get<std::string>() == "test-data");
  CHECK(j.at("drawbar_pull").get<double>() == 14.5);
  CHECK(j.at("torque").get<double>() == 4.2);
  CHECK(j.at("sinkage").get<double>() == Approx(0.0075).epsilon(1e-12));
  CHECK(j.at("towed_resistance").get<double>() == 6.5);  // -DP at slip 0
  expect_one_line_error(run(kCli, with_soils({"wheel", "--soil", "ding2011-simulant", "--diameter",
                                              "314.7 mm", "--width", "165 mm", "--load", "80 N",
                                              "--slip", "0.7", "--model", "test-data:" + kDing})),
                        "outside the tested slips [0, 0.6]");
  expect_one_line_error(run(kCli, with_soils({"wheel", "--soil", "ding2011-simulant", "--diameter",
                                              "30 cm", "--width", "165 mm", "--load", "80 N",
                                              "--model", "test-data:" + kDing})),
                        "is not the wheel of vehicle");
  expect_one_line_error(run(kCli, with_soils({"wheel", "--soil", "ding2011-simulant", "--diameter",
                                              "314.7 mm", "--width", "165 mm", "--load", "80 N",
                                              "--model", "test-data:/nonexistent.csv"})),
                        "/nonexistent.csv");
}

TEST_CASE("report, drive and a vehicle file take the test-data model") {
  const auto r =
      run(kCli, with_data({"report", "curiosity", "--soil", "marssim-sand", "--slope", "10",
                           "--model", "test-data:" + kCuriosityTests, "--format", "json"}));
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(parse_json(r.out).at("model").get<std::string>() == "test-data");
  expect_one_line_error(run(kCli, with_data({"report", "yutu", "--soil", "marssim-sand", "--model",
                                             "test-data:" + kCuriosityTests})),
                        "is not the wheel of vehicle");
  // A vehicle file naming its wheels' tests uses them without --model.
  test_support::TempDir dir;
  const auto vehicle = dir.path() / "tested.yaml";
  {
    std::ifstream in(kSource + "/vehicles/curiosity.yaml");
    std::ofstream out(vehicle);
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("id:", 0) == 0) line = "id: tested";
      out << line << "\n";
      if (line == "wheels:") out << "  test_data: " << kCuriosityTests << "\n";
    }
  }
  const auto own = run(kCli, {"report", vehicle.string(), "--soil-dir", kSource + "/soils",
                              "--soil", "marssim-sand", "--slope", "10", "--format", "json"});
  INFO(own.err);
  REQUIRE(own.status == 0);
  CHECK(parse_json(own.out).at("model").get<std::string>() == "test-data");
  // The drive, and its pass map written and read back.
  const std::string dem = (dir.path() / "flat.tif").string();
  REQUIRE(run(kCli, {"terrain", "generate", "--size", "12m", "--resolution", "5cm", "--rms", "0",
                     "-o", dem})
              .status == 0);
  const std::string passes = (dir.path() / "passes.tif").string();
  const auto d = run(kCli, with_data({"drive", "curiosity", "--terrain", dem, "--soil",
                                      "marssim-sand", "--start", "4,6", "--distance", "3m", "--dt",
                                      "1s", "--model", "test-data:" + kCuriosityTests,
                                      "--passes-out", passes, "--format", "json"}));
  INFO(d.err);
  REQUIRE(d.status == 0);
  const auto last = parse_json(d.out).at("steps").get_ref<const Json::array_t&>().back();
  CHECK(last.at("wheels").at(2).at("pass").get<double>() == 3);
  const auto again =
      run(kCli, with_data({"drive", "curiosity", "--terrain", dem, "--soil", "marssim-sand",
                           "--start", "4,6", "--distance", "1m", "--dt", "1s", "--model", "bekker",
                           "--passes-in", passes, "--format", "json"}));
  INFO(again.err);
  REQUIRE(again.status == 0);
  CHECK(parse_json(again.out).at("steps").at(0).at("wheels").at(0).at("pass").get<double>() == 4);
  expect_one_line_error(run(kCli, with_data({"drive", "curiosity", "--terrain", dem, "--soil",
                                             "marssim-sand", "--start", "4,6", "--distance", "1m",
                                             "--passes-out", (dir.path() / "p.asc").string()})),
                        "must end in .tif");
}

TEST_CASE("synth takes the test-data model and refuses to vary the tested wheel") {
  test_support::TempDir dir;
  const auto study = [&](const std::string& variable) {
    const auto path = dir.path() / "study.yaml";
    std::ofstream(path) << "id: study\nvehicle: curiosity\nsoils: [marssim-sand]\n"
                        << "slopes: [0 deg, 15 deg]\nmodel: test-data:" << kCuriosityTests
                        << "\nvariables:\n  " << variable
                        << "\nconstraints:\n  drawbar_pull_to_weight: {min: 0.1}\n"
                        << "objective: {minimize: energy_per_metre}\n";
    return path.string();
  };
  const auto ok =
      run(kCli, with_data({"synth", study("wheels.count: {min: 4, max: 8}"), "--format", "json"}));
  INFO(ok.err);
  // Only the wheel count's range stops the objective: the study is unbounded, which is exit
  // status 1 with the report on standard output (docs/synthesis.md, the exit status).
  REQUIRE(ok.status == 1);
  CHECK(parse_json(ok.out).at("status").get<std::string>() == "unbounded");
  expect_one_line_error(
      run(kCli, with_data({"synth", study("wheels.diameter: {min: 0.3 m, max: 0.6 m}")})),
      "cannot vary with test-data wheels");
}
