// `terramech mfp` through the real executable.
#include <catch2/catch.hpp>

#include "support.hpp"

using Catch::Matchers::Contains;
using test_support::Json;
using test_support::parse_json;
using test_support::run;

namespace {
const std::string kCli = TERRAMECH_CLI;
const std::string kVehicles = std::string(TERRAMECH_SOURCE_DIR) + "/vehicles";
}  // namespace

TEST_CASE("mfp --table reproduces the layout and counts of the seed's Fig. 5") {
  const auto r = run(kCli, {"mfp", "--diagonal", "2.397", "--min-diameter", "0.3", "--mode", "seed",
                            "--table", "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  CHECK(j.at("mode").get<std::string>() == "seed");
  const auto& rows = j.at("rows").get_ref<const Json::array_t&>();
  REQUIRE(rows.size() == 17);
  // RMPET Fig. 5: 14 rocks per 25 m^2 above 0.3 m, height 0.1598 m.
  CHECK(rows.at(7).at("min_diameter").get<double>() == 0.3);
  CHECK(rows.at(7).at("number_of_rocks").get<double>() == 14);
  CHECK(rows.at(7).at("rock_height").get<double>() == Approx(0.1598));
  for (std::size_t k = 1; k < rows.size(); ++k) {
    CHECK(rows.at(k).at("mean_free_path").get<double>() <
          rows.at(k - 1).at("mean_free_path").get<double>());
  }
}

TEST_CASE("mfp for a vehicle, with Monte Carlo and the scale sweep") {
  const auto r = run(kCli, {"mfp", "--vehicle", "curiosity", "--vehicle-dir", kVehicles, "--rocks",
                            "golombek:k=0.07", "--monte-carlo", "200000", "--seed", "3",
                            "--scale-sweep", "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  CHECK(j.at("diagonal").get<double>() == Approx(std::hypot(3.0, 2.7)));
  CHECK(j.at("mean_free_path_in_lengths").get<double>() ==
        Approx(j.at("mean_free_path").get<double>() / 3.0));
  CHECK(std::abs(j.at("monte_carlo_mean").get<double>() -
                 j.at("poisson_mean_distance").get<double>()) <
        4 * j.at("monte_carlo_stderr").get<double>());
  CHECK(j.at("scale_sweep").get_ref<const Json::array_t&>().size() == 61);
  CHECK(j.contains("best_scale"));
}

TEST_CASE("the report gives the mean free path when the vehicle has the geometry") {
  const auto r =
      run(kCli, {"report", "curiosity", "--soil", "marssim-sand", "--vehicle-dir", kVehicles,
                 "--soil-dir", std::string(TERRAMECH_SOURCE_DIR) + "/soils", "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  CHECK(j.at("mean_free_path").at("mean_free_path").get<double>() > 0.0);
  CHECK(j.at("mean_free_path").at("rocks").get<std::string>() == "vl2");
}

TEST_CASE("bad mfp input gets the one-line error") {
  const auto check = [](std::vector<std::string> args, const std::string& expected) {
    args.insert(args.begin(), "mfp");
    const auto r = run(kCli, args);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_THAT(r.err, Contains(expected));
  };
  check({"--diagonal", "-2", "--min-diameter", "0.3"}, "--diagonal: must be in (0, 1000]");
  check({"--diagonal", "2", "--min-diameter", "-0.3"}, "--min-diameter: must be in");
  check({"--diagonal", "2", "--min-diameter", "0.3", "--rocks", "golombek:k=1.5"},
        "rock abundance k must be in (0, 1), got 1.5");
  check({"--diagonal", "2", "--min-diameter", "0", "--rocks", "golombek:k=0.1"}, "diverges");
  check({"--diagonal", "2", "--max-rock-height", "5 mm", "--rocks", "golombek:k=0.1"}, "diverges");
  check({"--diagonal", "2", "--min-diameter", "0.3", "--rocks", "moon"},
        "unknown rock distribution \"moon\"");
  check({"--diagonal", "2", "--min-diameter", "0.3", "--rocks", "number:L=6.84"}, "lacks s=");
  check({"--min-diameter", "0.3"}, "give --vehicle V or --diagonal R");
  check({"--diagonal", "2"}, "give --max-rock-height H or --min-diameter D0");
  check({"--vehicle", "m113", "--vehicle-dir", kVehicles, "--min-diameter", "0.3", "--mode", "seed",
         "--rocks", "number:L=1,s=2"},
        "has no area law");
  check({"--diagonal", "2", "--min-diameter", "0.3", "--monte-carlo", "10"},
        "Monte Carlo rock count must be in [1000, 1e8]");
}
