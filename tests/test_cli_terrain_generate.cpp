// terramech terrain generate, stats and traversability through the real executable: the
// generated site meets its parameters (RMS height, crater and rock counts against their laws),
// the same seed gives the same bytes, traversability agrees with the report's maximum slope and
// operating point, and bad input is exit 2 with one line and nothing left behind.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "support.hpp"

using Catch::Matchers::Contains;
using test_support::Json;
using test_support::parse_json;
using test_support::run;
using test_support::slurp;

namespace {

const std::string kCli = TERRAMECH_CLI;
const std::string kSource = TERRAMECH_SOURCE_DIR;

test_support::RunResult cli(const std::vector<std::string>& args) {
  return run(kCli, args);
}

// An ESRI ASCII grid of n x n cells of `cell` m rising to the east at `degrees`.
std::string tilted_plane(std::size_t n, double cell, double degrees) {
  std::ostringstream s;
  s.precision(17);
  s << "ncols " << n << "\nnrows " << n << "\nxllcorner 0\nyllcorner 0\ncellsize " << cell << "\n";
  const double t = std::tan(degrees * std::numbers::pi / 180.0);
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < n; ++c)
      s << (c ? " " : "") << t * (static_cast<double>(c) + 0.5) * cell;
    s << "\n";
  }
  return s.str();
}

void check_bad(const std::vector<std::string>& args, const std::string& expected) {
  const auto r = cli(args);
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_THAT(r.err, Contains(expected));
}

}  // namespace

TEST_CASE("generate meets its RMS height, stats reads it back in every format") {
  test_support::TempDir dir;
  for (const char* ext : {".tif", ".asc", ".pgm"}) {
    const std::string dem = (dir.path() / (std::string("site") + ext)).string();
    const auto g = cli({"terrain", "generate", "--size", "16m", "--size-y", "12m", "--resolution",
                        "5cm", "--hurst", "0.6", "--rms", "7cm", "--seed", "3", "-o", dem});
    REQUIRE(g.status == 0);
    const auto s = cli({"terrain", "stats", dem, "--format", "json"});
    REQUIRE(s.status == 0);
    const auto j = parse_json(s.out);
    INFO(ext);
    CHECK(j.at("columns").get<double>() == 320);
    CHECK(j.at("rows").get<double>() == 240);
    CHECK(j.at("cell_x").get<double>() == Approx(0.05).epsilon(1e-12));
    // Float32 (GeoTIFF), shortest decimal (ASC) or 16-bit steps (PGM, 1/65535 of the range).
    CHECK(j.at("rms_height").get<double>() ==
          Approx(0.07).epsilon(std::string(ext) == ".pgm" ? 1e-4 : 1e-6));
    CHECK(j.at("hurst").get<double>() > 0.45);
    CHECK(j.at("hurst").get<double>() < 0.7);
    CHECK(j.at("slope_p50").get<double>() <= j.at("slope_p95").get<double>());
    CHECK(j.at("slope_p95").get<double>() <= j.at("slope_max").get<double>());
  }
}

TEST_CASE("the same seed gives the same bytes, another seed another site") {
  test_support::TempDir dir;
  const auto p = [&](const std::string& n) { return (dir.path() / n).string(); };
  const std::vector<std::string> base{"terrain", "generate",  "--size", "8m",      "--resolution",
                                      "10cm",    "--craters", "moon",   "--rocks", "vl2"};
  for (const char* run_name : {"a", "b"}) {
    auto args = base;
    for (const std::string& a : {std::string("-o"), p(std::string(run_name) + ".tif"),
                                 std::string("--craters-csv"), p(std::string(run_name) + "-c.csv"),
                                 std::string("--rocks-csv"), p(std::string(run_name) + "-r.csv")})
      args.push_back(a);
    REQUIRE(cli(args).status == 0);
  }
  CHECK(slurp(p("a.tif")) == slurp(p("b.tif")));
  CHECK(slurp(p("a-c.csv")) == slurp(p("b-c.csv")));
  CHECK(slurp(p("a-r.csv")) == slurp(p("b-r.csv")));
  auto other = base;
  for (const std::string& a :
       {std::string("--seed"), std::string("8"), std::string("-o"), p("c.tif")})
    other.push_back(a);
  REQUIRE(cli(other).status == 0);
  CHECK(slurp(p("a.tif")) != slurp(p("c.tif")));
}

TEST_CASE("crater and rock counts per size bin agree with their laws") {
  test_support::TempDir dir;
  const auto p = [&](const std::string& n) { return (dir.path() / n).string(); };
  REQUIRE(cli({"terrain",
               "generate",
               "--size",
               "100m",
               "--resolution",
               "25cm",
               "--craters",
               "moon",
               "--crater-min",
               "1m",
               "--rocks",
               "golombek:k=0.1",
               "--min-rock-diameter",
               "25cm",
               "--seed",
               "11",
               "--craters-csv",
               p("c.csv"),
               "--rocks-csv",
               p("r.csv"),
               "-o",
               p("s.tif")})
              .status == 0);
  const auto s = cli({"terrain", "stats", p("s.tif"), "--craters-csv", p("c.csv"), "--rocks-csv",
                      p("r.csv"), "--format", "json"});
  REQUIRE(s.status == 0);
  const auto j = parse_json(s.out);
  for (const char* what : {"craters", "rocks"}) {
    INFO(what);
    double observed = 0;
    double chi2 = 0;
    int bins = 0;
    for (const auto& b : j.at(what).at("bins").get_ref<const Json::array_t&>()) {
      observed += b.at("observed").get<double>();
      const double e = b.at("expected").get<double>();
      if (e >= 5) {  // Pearson's chi-square over the bins with enough expected
        chi2 += (b.at("observed").get<double>() - e) * (b.at("observed").get<double>() - e) / e;
        ++bins;
      }
    }
    CHECK(observed == j.at(what).at("count").get<double>());
    REQUIRE(bins >= 3);
    // 99.9 % quantile of chi-square with up to 6 degrees of freedom is 22.5.
    CHECK(chi2 < 22.5);
  }
  // The moon law (Trask): N(>=D) = 10^-1.1 D^-2 per m^2 between 1 and 20 m over 10^4 m^2.
  double expected = 0;
  for (const auto& b : j.at("craters").at("bins").get_ref<const Json::array_t&>())
    expected += b.at("expected").get<double>();
  CHECK(expected == Approx(1e4 * std::pow(10.0, -1.1) * (1.0 - 1.0 / 400.0)).epsilon(1e-9));
}

TEST_CASE("a soil map from rules feeds traversability, its cells are all counted") {
  test_support::TempDir dir;
  const auto p = [&](const std::string& n) { return (dir.path() / n).string(); };
  dir.write("rules.yaml",
            "default: lunar-regolith\nrules:\n  - soil: hit-lss1\n    patches: {fraction: 30 %, "
            "size: 2 m}\n  - soil: toyoura-sand-ishigami\n    inside_craters: true\n");
  REQUIRE(cli({"terrain", "generate", "--size", "12m", "--resolution", "10cm", "--craters", "moon",
               "--soil-map", p("rules.yaml"), "--soil-map-output", p("soil.tif"), "--soil-dir",
               kSource + "/soils", "-o", p("s.tif")})
              .status == 0);
  const auto t =
      cli({"terrain", "traversability", p("s.tif"), "--vehicle", "yutu", "--vehicle-dir",
           kSource + "/vehicles", "--soil-map", p("soil.tif"), "--soil-dir", kSource + "/soils",
           "--model", "bekker", "-o", p("t.tif"), "--format", "json"});
  INFO(t.err);
  REQUIRE(t.status == 0);
  const auto j = parse_json(t.out);
  CHECK(j.at("soils").get_ref<const Json::array_t&>().size() == 3);
  double cells = 0;
  for (const auto& [k, v] : j.at("cells").get_ref<const Json::object_t&>())
    cells += v.get<double>();
  CHECK(cells == 120 * 120);
  CHECK(std::filesystem::exists(p("t.tif")));
}

TEST_CASE("traversability agrees with the report: its maximum slope and its energy per metre") {
  test_support::TempDir dir;
  const auto p = [&](const std::string& n) { return (dir.path() / n).string(); };
  const std::vector<std::string> data{"--vehicle-dir", kSource + "/vehicles",
                                      "--soil-dir",    kSource + "/soils",
                                      "--model",       "bekker"};
  auto report_args =
      std::vector<std::string>{"report", "yutu", "--soil", "lunar-regolith", "--format", "json"};
  report_args.insert(report_args.end(), data.begin() + 2, data.end());
  report_args.insert(report_args.end(), {"--vehicle-dir", kSource + "/vehicles"});
  const auto report = cli(report_args);
  REQUIRE(report.status == 0);
  const auto rj = parse_json(report.out);
  const double max_slope = rj.at("max_slope").get<double>() * 180.0 / std::numbers::pi;
  const double level_energy = rj.at("operating_point").at("energy_per_metre").get<double>();
  const auto trav = [&](const std::string& dem) {
    auto args = std::vector<std::string>{"terrain", "traversability", dem,  "--vehicle", "yutu",
                                         "--soil",  "lunar-regolith", "-o", p("t.tif"),  "--format",
                                         "json"};
    args.insert(args.end(), data.begin(), data.end());
    const auto r = cli(args);
    INFO(r.err);
    REQUIRE(r.status == 0);
    return parse_json(r.out);
  };
  // Flat ground: every cell goes, at the report's level energy per metre.
  REQUIRE(cli({"terrain", "generate", "--size", "4m", "--resolution", "10cm", "--rms", "0m", "-o",
               p("flat.tif")})
              .status == 0);
  const auto flat = trav(p("flat.tif"));
  CHECK(flat.at("traversable_fraction").get<double>() == 1.0);
  CHECK(flat.at("mean_energy_per_metre").get<double>() == Approx(level_energy).epsilon(1e-12));
  CHECK(flat.at("soils").at(0).at("max_slope").get<double>() ==
        Approx(rj.at("max_slope").get<double>()).epsilon(1e-12));
  // A plane half a degree below the maximum slope goes everywhere; half a degree above, nowhere.
  dir.write("below.asc", tilted_plane(20, 0.5, max_slope - 0.5));
  dir.write("above.asc", tilted_plane(20, 0.5, max_slope + 0.5));
  CHECK(trav(p("below.asc")).at("traversable_fraction").get<double>() == 1.0);
  const auto above = trav(p("above.asc"));
  CHECK(above.at("traversable_fraction").get<double>() == 0.0);
  CHECK(above.at("cells").at("too_steep").get<double>() == 400);
}

TEST_CASE("bad terrain input is exit 2 with one line, and leaves nothing behind") {
  test_support::TempDir dir;
  const auto p = [&](const std::string& n) { return (dir.path() / n).string(); };
  const std::string out = p("s.tif");
  const std::vector<std::string> gen{"terrain", "generate", "--size", "4m", "--resolution", "10cm"};
  const auto with = [&](std::vector<std::string> extra) {
    auto a = gen;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  check_bad(with({"--hurst", "1", "-o", out}), "Hurst exponent must be in (0, 1)");
  check_bad(with({"--hurst", "0", "-o", out}), "Hurst exponent must be in (0, 1)");
  check_bad({"terrain", "generate", "--size", "-4m", "-o", out}, "--size");
  check_bad({"terrain", "generate", "--size", "0m", "-o", out}, "--size");
  check_bad({"terrain", "generate", "--size", "4m", "--resolution", "3m", "-o", out},
            "coarser than half the size");
  check_bad({"terrain", "generate", "--size", "4m", "--resolution", "2 kg", "-o", out},
            "--resolution");
  check_bad(with({"-o", p("s.png")}), ".png");
  check_bad(with({"--craters", "mars", "-o", out}), "unknown crater law");
  check_bad(with({"--rocks", "golombek:k=2", "-o", out}), "(0, 1)");
  check_bad(with({"--craters-csv", p("c.csv"), "-o", out}), "no craters to list");
  check_bad(with({"--rocks", "vl2", "--rocks-csv", out, "-o", out}), "its own file");
  dir.write("rules.yaml", "default: no-such-soil\n");
  check_bad(with({"--soil-map", p("rules.yaml"), "--soil-map-output", p("m.tif"), "--soil-dir",
                  kSource + "/soils", "-o", out}),
            "no-such-soil");
  CHECK(!std::filesystem::exists(out));
  CHECK(!std::filesystem::exists(p("m.tif")));
  CHECK(!std::filesystem::exists(p("c.csv")));

  check_bad({"terrain", "stats", p("missing.tif")}, "missing.tif");
  dir.write("text.tif", "this is not a GeoTIFF\n");
  check_bad({"terrain", "stats", p("text.tif")}, "text.tif");
  dir.write("nan.asc",
            "ncols 4\nnrows 4\nxllcorner 0\nyllcorner 0\ncellsize 1\n"
            "NODATA_value -1\n-1 -1 -1 -1\n-1 -1 -1 -1\n-1 -1 -1 -1\n-1 -1 -1 -1\n");
  check_bad({"terrain", "stats", p("nan.asc")}, "every one of its 16 cells is nodata");
  dir.write("tiny.asc", "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n3 4\n");
  check_bad({"terrain", "stats", p("tiny.asc")}, "at least 4 x 4 cells");
  REQUIRE(cli(with({"-o", out})).status == 0);
  check_bad({"terrain", "traversability", out, "--vehicle", "yutu", "--vehicle-dir",
             kSource + "/vehicles", "-o", p("t.tif")},
            "--soil");
  check_bad({"terrain", "traversability", out, "--vehicle", "yutu", "--vehicle-dir",
             kSource + "/vehicles", "--soil", "lunar-regolith", "--soil-dir", kSource + "/soils",
             "-o", out},
            "input of this run");
  CHECK(!std::filesystem::exists(p("t.tif")));
}
