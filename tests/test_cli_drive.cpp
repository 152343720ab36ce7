// terramech drive and dimension through the real executable: the JSON contract of
// docs/traverse.md, CSV and text, and the same figures as the library.
#include <catch2/catch.hpp>

#include <cmath>

#include "support.hpp"

using Catch::Matchers::Contains;
using test_support::parse_json;
using test_support::run;

namespace {

const std::string kCli = TERRAMECH_CLI;
const std::string kSource = TERRAMECH_SOURCE_DIR;

std::vector<std::string> with_data(std::vector<std::string> args) {
  for (const std::string& a : {std::string("--vehicle-dir"), kSource + "/vehicles",
                               std::string("--soil-dir"), kSource + "/soils"})
    args.push_back(a);
  return args;
}

}  // namespace

TEST_CASE("drive --format json follows the contract, csv has a row per step") {
  test_support::TempDir dir;
  const std::string dem = (dir.path() / "site.tif").string();
  REQUIRE(run(kCli, {"terrain", "generate", "--size", "12m", "--resolution", "5cm", "--rms", "2cm",
                     "-o", dem})
              .status == 0);
  const auto r = run(
      kCli,
      with_data({"drive", "curiosity", "--terrain", dem, "--soil", "marssim-sand", "--start", "4,6",
                 "--heading", "0", "--distance", "50cm", "--model", "bekker", "--format", "json"}));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  const auto& s = j["summary"];
  CHECK(s["status"].str() == "arrived");
  CHECK(s["vehicle"].str() == "curiosity");
  CHECK(s["distance"].num() == Approx(0.5).margin(0.005));
  CHECK(s["duration"].num() == Approx(10.0).margin(0.1));
  CHECK(s["max_torque"].arr().size() == 6);
  CHECK(s["track_width_assumed"].boolean());
  CHECK(s["wall_time"].num() >= 0.0);
  const auto& steps = j["steps"].arr();
  REQUIRE(steps.size() == static_cast<std::size_t>(s["steps"].num()));
  double energy = 0;
  for (const auto& st : steps) {
    energy += st["power"].num() * 0.1;
    CHECK(st["energy"].num() == Approx(energy).epsilon(1e-9));
    REQUIRE(st["wheels"].arr().size() == 6);
    for (const auto& w : st["wheels"].arr()) {
      CHECK(w["soil"].str() == "marssim-sand");
      CHECK(w["normal_load"].num() > 0.0);
    }
  }
  CHECK(s["energy"].num() == Approx(energy).epsilon(1e-9));
  const auto csv = run(
      kCli, with_data({"drive", "curiosity", "--terrain", dem, "--soil", "marssim-sand", "--start",
                       "4,6", "--distance", "50cm", "--model", "bekker", "--format", "csv"}));
  REQUIRE(csv.status == 0);
  CHECK(std::count(csv.out.begin(), csv.out.end(), '\n') ==
        static_cast<std::ptrdiff_t>(steps.size()) + 1);
  CHECK_THAT(csv.out, Contains("w6_sinkage_m"));
  const auto text =
      run(kCli, with_data({"drive", "curiosity", "--terrain", dem, "--soil", "marssim-sand",
                           "--start", "4,6", "--distance", "50cm", "--model", "bekker"}));
  REQUIRE(text.status == 0);
  CHECK_THAT(text.out, Contains("arrived"));
  CHECK_THAT(text.out, Contains("track width assumed"));
}

TEST_CASE("dimension --format json: cases, worst case, factors and design values") {
  const auto r = run(kCli, with_data({"dimension", "curiosity", "--soil", "marssim-sand", "--model",
                                      "bekker", "--format", "json"}));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  CHECK(j["all_arrived"].boolean());
  REQUIRE(j["cases"].arr().size() == 5);
  for (const char* k : {"max_torque", "mean_torque", "mean_power", "specific_energy", "slip"}) {
    INFO(k);
    double worst = 0;
    for (const auto& c : j["cases"].arr())
      worst = std::max(worst, c[k].num());
    CHECK(j["worst"][k]["value"].num() == worst);
    CHECK(
        j["design"][k].num() ==
        Approx(worst * (1 + j["factors"][k].num() + j["factors"]["margin"].num())).epsilon(1e-12));
  }
  CHECK(j["factors"]["max_torque"].num() == 0.25);
  CHECK(j["factors"]["margin"].num() == 0.15);
}

TEST_CASE("drive --format html: the path over the hillshade and four time plots") {
  test_support::TempDir dir;
  const std::string dem = (dir.path() / "site.tif").string();
  REQUIRE(run(kCli, {"terrain", "generate", "--size", "12m", "--resolution", "5cm", "--rms", "2cm",
                     "-o", dem})
              .status == 0);
  const std::string page = (dir.path() / "drive.html").string();
  const auto r = run(kCli, with_data({"drive", "curiosity", "--terrain", dem, "--soil",
                                      "marssim-sand", "--start", "4,6", "--distance", "50cm",
                                      "--model", "bekker", "--format", "html", "-o", page}));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string html = test_support::slurp(page);
  CHECK_THAT(html, Contains("<polyline class=\"path\""));
  CHECK_THAT(html, Contains("data:image/png;base64,iVBORw0KGgo"));  // a PNG
  CHECK(std::count(html.begin(), html.end(), '\n') > 10);
  std::size_t plots = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1))
    ++plots;
  CHECK(plots == 5);  // the map and four time plots
  for (const char* title : {"Speed", "Slip", "Torque per wheel", "Power"}) {
    CHECK_THAT(html, Contains(title));
  }
  CHECK(html.find("nan") == std::string::npos);
}
