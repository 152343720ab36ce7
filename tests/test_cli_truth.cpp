// Every output tells the truth (issue 30, "Files and help"): the README's claims (the soil
// count, the "Formats" section: `#` context lines and SI units in every CSV header, round-off
// shown as 0) read against the outputs; soil diff's uncertainty in its value's unit;
// traversability counts as JSON integers; vehicle show and validate; the help texts say what
// the code does; an unknown option gets a suggestion; a mass in pounds names lbm.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "support.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;
using Catch::Matchers::StartsWith;
using test_support::Json;
using test_support::parse_json;
using test_support::run;
using test_support::slurp;
using test_support::TempDir;

namespace {

// TERRAMECH_TEST_CLI=<another build> runs the cases against it (to see them fail before a fix).
const std::string kCli = test_support::cli_under_test();
const std::string kSource = TERRAMECH_SOURCE_DIR;

// A run with the shipped soils and vehicles (the defaults when neither directory is set).
test_support::RunResult cli(const std::vector<std::string>& args) {
  return run(kCli, args);
}

// The README's "Formats and -o" section.
std::string formats_section() {
  const std::string readme = slurp(kSource + "/README.md");
  const auto begin = readme.find("## Formats and `-o`");
  REQUIRE(begin != std::string::npos);
  const auto end = readme.find("\n## ", begin + 1);
  return readme.substr(begin, end - begin);
}

// A DEM of `size` with the given rms, written by terrain generate into `dir`.
std::string site(const TempDir& dir, const std::string& name = "site.tif") {
  const std::string dem = (dir.path() / name).string();
  REQUIRE(run(kCli, {"terrain", "generate", "--size", "8m", "--resolution", "10cm", "--rms", "1cm",
                     "-o", dem})
              .status == 0);
  return dem;
}

}  // namespace

TEST_CASE("README: the soil count is the number of files in soils/") {
  // README said "30 cited soils" with 31 in soils/.
  const std::string readme = slurp(kSource + "/README.md");
  std::smatch m;
  REQUIRE(std::regex_search(readme, m, std::regex(R"(`soils/`: (\d+) cited soils)")));
  CHECK(std::stoul(m[1].str()) == test_support::soil_ids_in(kSource + "/soils").size());
}

TEST_CASE("README Formats: every CSV opens with # context lines, then SI units in its header") {
  // report, mfp, soil list, vehicle list, drive, curve and terrain stats wrote no # lines; the
  // compare CSV wrote `diameter [m]` headers and 6-digit numbers.
  const std::string formats = formats_section();
  CHECK_THAT(formats, Contains("`#` lines for") && Contains("context"));
  CHECK_THAT(formats, Contains("round-off as 0"));
  TempDir dir;
  const std::string dem = site(dir);
  const std::vector<std::vector<std::string>> commands = {
      {"wheel", "--soil", "marssim-sand", "--diameter", "0.5", "--width", "0.4", "--load", "300",
       "--slip", "0.2"},
      {"track", "--soil", "marssim-sand", "--length", "1 m", "--width", "0.3 m", "--load", "2 kN",
       "--slip", "0.2"},
      {"curve", "--soil", "marssim-sand", "--diameter", "0.5", "--width", "0.4", "--load", "300"},
      {"report", "curiosity", "--soil", "marssim-sand", "--slope", "5"},
      {"mfp", "--diagonal", "2.397", "--min-diameter", "0.3"},
      {"compare", "--soil", "ding2011-simulant", "--data",
       kSource + "/tests/data/ding2011-smooth.csv", "--model", "bekker"},
      {"drive", "curiosity", "--terrain", dem, "--soil", "marssim-sand", "--start", "3,4",
       "--heading", "0", "--distance", "20cm", "--model", "bekker"},
      {"terrain", "stats", dem},
      {"soil", "list"},
      {"vehicle", "list"}};
  for (auto args : commands) {
    args.insert(args.end(), {"--format", "csv"});
    const auto r = cli(args);
    INFO(args.front() << " " << args[1] << ": " << r.err);
    REQUIRE(r.status == 0);
    const std::string title =
        args.front() == "terrain" || args.front() == "soil" || args.front() == "vehicle"
            ? "# terramech " + args[0] + " " + args[1]
            : "# terramech " + args[0];
    CHECK_THAT(r.out, StartsWith(title));
    std::istringstream in(r.out);
    std::string line;
    while (std::getline(in, line) && line.rfind('#', 0) == 0) {
    }
    // The header: names of letters, digits and underscores (the unit after the last one), no
    // `[unit]` and no spaces.
    std::istringstream header(line);
    std::size_t columns = 0;
    for (std::string column; std::getline(header, column, ',');) {
      INFO(column);
      CHECK(std::regex_match(column, std::regex(R"([a-z][A-Za-z0-9_^()+]*)")));
      ++columns;
    }
    // One rectangular table.
    while (std::getline(in, line)) {
      if (line.find('"') != std::string::npos) continue;  // a quoted name may hold commas
      CHECK(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1 == columns);
    }
  }
}

TEST_CASE("README Formats: terrain stats shows round-off of a zero-mean surface as 0") {
  // `mean -1.511e-17 m` for a surface generated with mean 0.
  TempDir dir;
  const auto r = run(kCli, {"terrain", "stats", site(dir)});
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains(", mean 0 m\n"));
  CHECK_THAT(r.out, !Contains("e-1"));
  // The CSV and JSON keep the exact value (text only shows round-off as 0).
  const auto j = parse_json(run(kCli, {"terrain", "stats", site(dir), "--format", "json"}).out);
  CHECK(std::abs(j.at("mean_height").get<double>()) < 1e-9);
}

namespace {

// The line of `soil show`'s text that begins with `key` and a space, without its newline.
std::string row(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with(key + " ")) return line;
  }
  FAIL("no row " << key << " in:\n" << text);
  return {};
}

}  // namespace

TEST_CASE("soil diff and soil show give an uncertainty in the unit of its value") {
  // `+/- 0.08727 (SI)` beside `35 deg`.
  const auto r = cli({"soil", "diff", "lunar-regolith", "marssim-sand"});
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("lunar-regolith: +/- 5 deg"));
  CHECK_THAT(r.out, Contains("+/- 40 kg/m^3"));
  CHECK_THAT(r.out, !Contains("(SI)"));
  const auto show = cli({"soil", "show", "lunar-regolith"});
  CHECK_THAT(row(show.out, "uncertainty.shear.friction_angle"), Contains("  +/- 5 deg"));
}

TEST_CASE("soil show says whether each uncertainty is sourced or a class default") {
  // lunar-regolith: phi and density from the source, K a class default (docs/soils.md).
  const auto show = cli({"soil", "show", "lunar-regolith"});
  REQUIRE(show.status == 0);
  CHECK_THAT(row(show.out, "uncertainty.shear.friction_angle"), EndsWith(" +/- 5 deg (source)"));
  CHECK_THAT(row(show.out, "uncertainty.shear.shear_deformation_modulus"),
             EndsWith(" +/- 0.009 m (class default)"));
  const auto json = cli({"soil", "show", "lunar-regolith", "--format", "json"});
  REQUIRE(json.status == 0);
  const auto u = parse_json(json.out).at("uncertainty");
  CHECK(u.at("shear.friction_angle").at("basis").get<std::string>() == "source");
  CHECK(u.at("shear.friction_angle").at("plus_minus").get<double>() ==
        Approx(5 * 3.141592653589793 / 180));
  CHECK(u.at("shear.shear_deformation_modulus").at("basis").get<std::string>() == "class-default");
  CHECK(u.at("shear.shear_deformation_modulus").at("plus_minus").get<double>() == Approx(0.009));
}

TEST_CASE("terrain traversability writes its counts as JSON integers") {
  // "go": 555.0 against docs/json.md (a count is an integer).
  TempDir dir;
  const std::string dem = site(dir);
  const auto t =
      cli({"terrain", "traversability", dem, "--vehicle", "yutu", "--soil", "marssim-sand",
           "--model", "bekker", "-o", (dir.path() / "t.tif").string(), "--format", "json"});
  INFO(t.err);
  REQUIRE(t.status == 0);
  const auto j = parse_json(t.out);
  std::int64_t cells = 0;
  for (const auto& [k, v] : j.at("cells").get_ref<const Json::object_t&>()) {
    INFO(k);
    CHECK(v.is_number_integer());
    cells += v.get<std::int64_t>();
  }
  CHECK(cells == 80 * 80);
  CHECK(j.at("rocks_too_tall").is_number_integer());
}

TEST_CASE("vehicle show has --format text or json and every field, and validate takes a file") {
  // show had no --format and left out grousers, driven wheels, wheels per rut, chassis and
  // steering; `vehicle validate FILE` said the file is not a directory.
  auto r = cli({"vehicle", "show", "curiosity"});
  REQUIRE(r.status == 0);
  for (const char* s : {"driven", "per rut", "grousers", "steering", "chassis"})
    CHECK_THAT(r.out, Contains(s));
  r = cli({"vehicle", "show", "curiosity", "--format", "json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  CHECK(j.at("id").get<std::string>() == "curiosity");
  CHECK(j.at("mass").get<double>() == 899.0);
  const auto& w = j.at("wheels");
  CHECK(w.at("count").get<int>() == 6);
  CHECK(w.at("driven").get<int>() == 6);
  CHECK(w.at("per_rut").get<int>() == 3);
  CHECK(w.at("grousers").at("count").is_number_integer());
  CHECK(j.at("steering").is_null());  // the file gives none
  CHECK(j.at("chassis").at("suspension").get<std::string>() == "rocker-bogie");
  // The pivots' assumption, once the chassis's free text, is in the provenance (issue 34).
  CHECK(j.at("chassis").at("assumed").get<std::string>().empty());
  CHECK_THAT(j.at("provenance").at("chassis.bogie_pivot").at("assumed").get<std::string>(),
             Contains("no source gives it"));
  TempDir steered;
  std::string text = slurp(kSource + "/vehicles/curiosity.yaml");
  text.replace(text.find("chassis:"), 0, "steering: {type: ackermann, max_steer_angle: 30 deg}\n");
  // A number added to a file with provenance needs its entry.
  text.replace(text.find("provenance:\n") + 12, 0,
               "  steering.max_steer_angle: {assumed: a test of steering}\n");
  const auto file = steered.write("steered.yaml", text);
  r = run(kCli, {"vehicle", "show", file.string(), "--format", "json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto st = parse_json(r.out).at("steering");
  CHECK(st.at("type").get<std::string>() == "ackermann");
  CHECK(st.at("max_steer_angle").get<double>() == Approx(30.0 * 3.14159265358979 / 180.0));
  CHECK_THAT(run(kCli, {"vehicle", "show", file.string()}).out,
             Contains("  steering   ackermann, inner wheel up to 30 deg"));
  TempDir dir;
  const auto out = dir.path() / "c.json";
  r = cli({"vehicle", "show", "curiosity", "-o", out.string()});
  REQUIRE(r.status == 0);
  CHECK(parse_json(slurp(out)) == j);
  r = cli({"vehicle", "show", "curiosity", "--format", "csv"});
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("text or json") && Contains("\"csv\""));

  const std::string shipped = kSource + "/vehicles/curiosity.yaml";
  r = run(kCli, {"vehicle", "validate", shipped});
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Contains(shipped + " is valid"));
  const auto bad = dir.write("bad.yaml", "name: x\nmass: -3 kg\n");
  r = run(kCli, {"vehicle", "validate", bad.string()});
  CHECK(r.status == 1);
  CHECK_THAT(r.out, Contains("is invalid"));
}

TEST_CASE("the wheel's help says what the code does") {
  // Titled "Closed-form Bekker rigid wheel" with Wong-Reece the default; --slip said [0, 1]
  // though -1 to 1 is accepted; --multipass said "the default" but Wong-Reece wheels have no
  // ruts.
  auto r = run(kCli, {"--help"});
  CHECK_THAT(r.out, !Contains("Closed-form Bekker rigid wheel"));
  CHECK_THAT(r.out, Contains("Wong-Reece by default"));
  r = run(kCli, {"wheel", "--help"});
  CHECK_THAT(r.out, Contains("Slip in [-1, 1]"));
  r = run(kCli, {"report", "--help"});
  CHECK_THAT(r.out, Contains("wong-reece model has no ruts"));
  // A measured wheel needs no soil.
  r = run(kCli, {"wheel", "--model", "test-data:" + kSource + "/tests/data/ding2011-smooth.csv",
                 "--diameter", "0.3147 m", "--width", "0.165 m", "--load", "80 N", "--slip", "0.2",
                 "--format", "json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  CHECK(j.at("inputs").at("soil").is_null());
  CHECK(j.at("drawbar_pull").get<double>() > 0.0);
  r = run(kCli, {"wheel", "--diameter", "0.3 m", "--width", "0.11 m", "--load", "80 N"});
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("--soil is required"));
}

TEST_CASE("an unknown option gets the nearest option, and a mass in lb names lbm") {
  auto r = cli({"wheel", "--soil", "marssim-sand", "--diameter", "0.5", "--width", "0.4", "--load",
                "300", "--fromat", "json"});
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("did you mean --format?"));
  CHECK_THAT(r.err, Contains("see terramech wheel --help"));
  r = run(kCli, {"soil", "list", "--formt", "json"});
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("did you mean --format?"));
  r = run(kCli, {"soil", "list", "--zzzzzzzz"});
  CHECK(r.status == 2);
  CHECK_THAT(r.err, !Contains("did you mean"));
  r = cli({"report", "curiosity", "--soil", "marssim-sand", "--mass", "2000lb"});
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("is a force, expected a mass") && Contains("lbm"));
  CHECK_THAT(r.err, Contains("\"2000 lbm\""));
}
