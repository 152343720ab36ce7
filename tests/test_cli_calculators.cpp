// The wheel and track calculators through the real executable: textbook numbers, the JSON
// contract of docs/json.md, slip ranges and the text output.
#include <catch2/catch.hpp>

#include <cmath>

#include "support.hpp"

using Catch::Matchers::Contains;
using test_support::Json;
using test_support::parse_json;
using test_support::run;

namespace {

const std::string kCli = TERRAMECH_CLI;
const std::string kSoils = std::string(TERRAMECH_SOURCE_DIR) + "/soils";

test_support::RunResult cli(std::vector<std::string> args) {
  args.push_back("--soil-dir");
  args.push_back(kSoils);
  return run(kCli, args);
}

}  // namespace

TEST_CASE("wheel --format json gives Akin's LRV compaction resistance") {
  // Akin, ENAE 788X "Terramechanics 1", LRV example: R_c = 28.3 N per wheel for 259 N on a
  // 0.813 m x 0.229 m wheel (lunar soil n = 1, k_c = 1.4 kN/m^2, k_phi = 820 kN/m^3).
  const auto r =
      cli({"wheel", "--soil", "lunar-regolith", "--body", "moon", "--diameter", "32 in", "--width",
           "22.9 cm", "--load", "259 N", "--model", "bekker", "--format", "json"});
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  const auto j = parse_json(r.out);
  CHECK(j.at("model").get<std::string>() == "bekker");
  CHECK(j.at("inputs").at("diameter").get<double>() == Approx(0.8128));
  CHECK(j.at("inputs").at("gravity").get<double>() == 1.62);
  CHECK(j.at("inputs").at("slip").is_null());
  CHECK(j.at("compaction_resistance").get<double>() == Approx(28.3).margin(0.06));
  CHECK(j.at("soil_thrust").get<double>() == 0.0);
  CHECK(j.at("valid").get<bool>());
  CHECK(j.at("status").get<std::string>() == "ok");
  CHECK(j.at("warnings").get_ref<const Json::array_t&>().empty());
  for (const char* key : {"sinkage", "contact_length", "entry_angle", "bulldozing_resistance",
                          "max_soil_thrust", "drawbar_pull"}) {
    INFO(key);
    CHECK(std::isfinite(j.at(key).get<double>()));
  }
  CHECK(j.at("drawbar_pull").get<double>() == Approx(-j.at("compaction_resistance").get<double>() -
                                                     j.at("bulldozing_resistance").get<double>()));
}

TEST_CASE("a slip range gives one point per slip with the slip-dependent keys") {
  const auto r =
      cli({"wheel", "--soil", "dry-sand-lll", "--diameter", "0.5", "--width", "0.2", "--load",
           "1000", "--slip", "0:1:0.05", "--model", "bekker", "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  const auto& points = j.at("points").get_ref<const Json::array_t&>();
  REQUIRE(points.size() == 21);
  CHECK(points.front().at("slip").get<double>() == 0.0);
  CHECK(points.back().at("slip").get<double>() == 1.0);
  CHECK_FALSE(j.contains("soil_thrust"));
  CHECK(j.at("inputs").at("slip").at("step").get<double>() == 0.05);
  double previous = -1e300;
  for (const auto& p : points) {
    CHECK(p.at("drawbar_pull").get<double>() > previous);
    CHECK(p.at("soil_thrust").get<double>() <= j.at("max_soil_thrust").get<double>());
    previous = p.at("drawbar_pull").get<double>();
  }
}

TEST_CASE("an immobilised wheel has null figures, valid false and a warning") {
  const auto r = cli({"wheel", "--soil", "dry-sand-lll", "--diameter", "0.1", "--width", "0.02",
                      "--load", "5 kN", "--slip", "0.2", "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  CHECK(j.at("sinkage").is_null());
  CHECK(j.at("drawbar_pull").is_null());
  CHECK_FALSE(j.at("valid").get<bool>());
  CHECK(j.at("status").get<std::string>() == "immobilised");
  CHECK_THAT(j.at("warnings").at(0).get<std::string>(), Contains("immobilised"));
  const auto text = cli({"wheel", "--soil", "dry-sand-lll", "--diameter", "0.1", "--width", "0.02",
                         "--load", "5 kN"});
  CHECK_THAT(text.out, Contains("IMMOBILISED"));
  CHECK(text.out.find("nan") == std::string::npos);
}

TEST_CASE("the text output is a table with units") {
  const auto r = cli({"wheel", "--soil", "dry-sand-lll", "--diameter", "50 cm", "--width", "20 cm",
                      "--load", "1 kN", "--slip", "20 %"});
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("sinkage") && Contains(" m\n") && Contains("drawbar pull") &&
                        Contains(" N\n") && Contains("entry angle") && Contains(" deg\n"));
}

TEST_CASE("the track calculator gives the uniform-pressure track in JSON") {
  const auto r = cli({"track", "--soil", "dry-sand-lll", "--length", "2.67 m", "--width", "38 cm",
                      "--load", "50 kN", "--slip", "0.1:0.3:0.1", "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  CHECK(j.at("ground_pressure").get<double>() == Approx(50e3 / (2.67 * 0.38)));
  CHECK(j.at("points").get_ref<const Json::array_t&>().size() == 3);
  CHECK(j.at("valid").get<bool>());
  // Uniform pressure: the plate equation at the computed sinkage gives the ground pressure back
  // (dry sand, Wong Table 2.3: n = 1.1, k_c = 0.99 kN/m^(n+1), k_phi = 1528.43 kN/m^(n+2)).
  const double z = j.at("sinkage").get<double>();
  CHECK((990.0 / 0.38 + 1528430.0) * std::pow(z, 1.1) ==
        Approx(j.at("ground_pressure").get<double>()));
}

TEST_CASE("TERRAMECH_SOIL_DIR and soil paths are honoured") {
  const auto by_env =
      run(kCli,
          {"wheel", "--soil", "lete-sand", "--diameter", "0.5", "--width", "0.2", "--load", "1000"},
          {"TERRAMECH_SOIL_DIR=" + kSoils});
  CHECK(by_env.status == 0);
  const auto by_path = run(kCli, {"wheel", "--soil", kSoils + "/lete-sand.yaml", "--diameter",
                                  "0.5", "--width", "0.2", "--load", "1000"});
  CHECK(by_path.status == 0);
  CHECK(by_path.out == by_env.out);
}

TEST_CASE("wheel --model wong-reece gives the stress-integral keys, braked slips included") {
  const auto r = cli({"wheel", "--soil", "compact-sand-wong-reece", "--diameter", "49.4 in",
                      "--width", "6 in", "--load", "2006 lbf", "--model", "wong-reece", "--slip",
                      "-0.5:0.5:0.25", "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  CHECK(j.at("model").get<std::string>() == "wong-reece");
  const auto& points = j.at("points").get_ref<const Json::array_t&>();
  REQUIRE(points.size() == 5);
  for (const auto& p : points) {
    for (const char* key :
         {"sinkage", "entry_angle", "max_stress_angle", "exit_angle", "torque", "drawbar_pull",
          "soil_thrust", "compaction_resistance", "vertical_force_residual"}) {
      INFO(key);
      CHECK(std::isfinite(p.at(key).get<double>()));
    }
    CHECK(p.at("vertical_force_residual").get<double>() < 1e-9);
    CHECK(p.at("bulldozing_resistance").is_null());
    CHECK(p.at("drawbar_pull").get<double>() ==
          Approx(p.at("soil_thrust").get<double>() - p.at("compaction_resistance").get<double>()));
  }
  CHECK(points.at(0).at("tractive_efficiency").is_null());  // braked
  CHECK(points.at(4).at("tractive_efficiency").get<double>() > 0.0);
  CHECK(points.at(0).at("drawbar_pull").get<double>() < 0.0);
  // The Bekker closed form takes no braked slip.
  const auto bad = cli({"wheel", "--soil", "dry-sand-lll", "--diameter", "0.5", "--width", "0.2",
                        "--load", "1000", "--model", "bekker", "--slip", "-0.2"});
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Contains("braked wheels need --model wong-reece"));
}

TEST_CASE("curve gives drawbar pull, torque and sinkage against slip for several loads") {
  const auto r =
      cli({"curve", "--soil", "loose-sand-wong-reece", "--diameter", "49.4 in", "--width", "6 in",
           "--load", "1000 lbf", "--load", "2000 lbf", "--slip", "0:1:0.1", "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  REQUIRE(j.at("curves").get_ref<const Json::array_t&>().size() == 2);
  CHECK(j.at("curves").at(0).at("points").get_ref<const Json::array_t&>().size() == 11);
  // The heavier wheel sinks deeper at every slip.
  for (std::size_t k = 0; k < 11; ++k) {
    CHECK(j.at("curves").at(1).at("points").at(k).at("sinkage").get<double>() >
          j.at("curves").at(0).at("points").at(k).at("sinkage").get<double>());
  }
  const auto csv = cli({"curve", "--soil", "dry-sand-lll", "--diameter", "0.5", "--width", "0.2",
                        "--load", "500", "--model", "bekker", "--format", "csv"});
  CHECK(csv.status == 0);
  CHECK_THAT(csv.out, Catch::StartsWith("# terramech curve: "));  // # context lines (README)
  const auto table = csv.out.substr(csv.out.find("\nload_N,") + 1);
  CHECK(std::count(table.begin(), table.end(), '\n') == 1 + 51);
}

TEST_CASE("wheel --format html draws the Wong-Reece stresses around the rim at each slip") {
  const std::vector<std::string> wheel = {"wheel", "--soil",  "marssim-sand", "--diameter",
                                          "0.5 m", "--width", "0.4 m",        "--load",
                                          "500 N", "--slip",  "0:0.6:0.1"};
  auto html_args = wheel;
  html_args.insert(html_args.end(), {"--format", "html"});
  const auto r = cli(html_args);
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  const std::string& h = r.out;
  CHECK_THAT(h, Contains("<!DOCTYPE html>") && Contains("Stresses around the rim") &&
                    Contains("Normal stress around the rim") &&
                    Contains("Shear stress around the rim") &&
                    Contains("Drawbar pull against slip"));
  // Three slip plots and the two stress plots; seven slips, three marks a curve in each.
  const auto count = [&](const std::string& needle) { return test_support::count(h, needle); };
  CHECK(count("<svg") == 5);
  CHECK(count("class=\"mark\"") == 2 * 7 * 3);
  CHECK(count("data-series=\"slip 0.3\"") >= 2);
  // The page's figures are the JSON's: the drawbar pull at slip 0.3, as the table shows it.
  auto json_args = wheel;
  json_args.insert(json_args.end(), {"--format", "json"});
  const auto j = parse_json(cli(json_args).out);
  const double dp = j.at("points").at(3).at("drawbar_pull").get<double>();
  char cell[64];
  std::snprintf(cell, sizeof cell, "%.4g", dp);
  CHECK_THAT(h, Contains(std::string("<td class=\"num\">") + cell + "</td>"));
  // The warnings stand under the title, before the figures.
  CHECK(h.find("class=\"warning\"") < h.find("<table"));

  // A Bekker wheel has no stresses around the rim; -o wheel.html picks the format.
  const auto b = cli({"wheel", "--soil", "marssim-sand", "--diameter", "0.5 m", "--width", "0.4 m",
                      "--load", "500 N", "--slip", "0.2", "--model", "bekker", "--format", "html"});
  REQUIRE(b.status == 0);
  CHECK(b.out.find("Stresses around the rim") == std::string::npos);
  CHECK_THAT(b.out, Contains("data-figure=\"drawbar_pull\""));
}
