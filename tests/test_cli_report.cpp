// `terramech report` through the real executable: the JSON contract, the other formats, and
// every shipped vehicle on every shipped soil without a crash, a NaN or an infinity.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "support.hpp"
#include "terramech/io/format.hpp"

using Catch::Matchers::Contains;
using test_support::Json;
using test_support::parse_json;
using test_support::run;

namespace {

const std::string kCli = TERRAMECH_CLI;
const std::string kSource = TERRAMECH_SOURCE_DIR;

test_support::RunResult report(std::vector<std::string> args) {
  args.insert(args.begin(), "report");
  args.insert(args.end(),
              {"--soil-dir", kSource + "/soils", "--vehicle-dir", kSource + "/vehicles"});
  return run(kCli, args);
}

// Every number in the document, recursively, must be finite (the parser rejects NaN and
// infinity outright).
void check_case(const Json& c) {
  for (const char* key :
       {"vehicle", "soil", "slope", "weight", "elements", "totals", "operating_point", "max_slope",
        "steering", "warnings", "valid", "status"}) {
    INFO(key);
    CHECK(c.contains(key));
  }
  const auto& op = c.at("operating_point");
  for (const char* key : {"feasible", "slip", "torque_per_driven_wheel", "mechanical_power",
                          "energy_per_metre", "shortfall"}) {
    INFO(key);
    CHECK(op.contains(key));
  }
  const auto& t = c.at("totals");
  for (const char* key :
       {"compaction_resistance", "bulldozing_resistance", "gravitational_resistance", "soil_thrust",
        "drawbar_pull", "drawbar_pull_to_weight"}) {
    INFO(key);
    CHECK(t.contains(key));
  }
  if (c.at("status").get<std::string>() == "immobilised") {
    CHECK(t.at("drawbar_pull").is_null());
    CHECK_FALSE(op.at("feasible").get<bool>());
    return;
  }
  if (!op.at("feasible").get<bool>()) {
    CHECK(op.at("slip").is_null());
    CHECK(op.at("shortfall").get<double>() > 0.0);
    CHECK(c.at("status").get<std::string>() == "cannot_climb");
  } else {
    CHECK(op.at("shortfall").get<double>() == 0.0);
    CHECK(op.at("slip").get<double>() >= 0.0);
    CHECK(op.at("slip").get<double>() < 1.0);
  }
  double rc = 0, rb = 0, h = 0;
  for (const auto& e : c.at("elements").get_ref<const Json::array_t&>()) {
    CHECK(e.contains("normal_load"));
    rc += e.at("compaction_resistance").get<double>();
    rb += e.at("bulldozing_resistance").get<double>();
    h += e.at("soil_thrust").get<double>();
  }
  CHECK(t.at("compaction_resistance").get<double>() == Approx(rc).epsilon(1e-12));
  CHECK(t.at("bulldozing_resistance").get<double>() == Approx(rb).epsilon(1e-12));
  CHECK(t.at("soil_thrust").get<double>() == Approx(h).epsilon(1e-12));
}

}  // namespace

TEST_CASE("report --format json follows the contract") {
  const auto r =
      report({"curiosity", "--soil", "marssim-sand", "--slope", "10", "--format", "json"});
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  const auto j = parse_json(r.out);
  check_case(j);
  CHECK(j.at("vehicle").get<std::string>() == "curiosity");
  CHECK(j.at("slope").get<double>() == Approx(10 * std::numbers::pi / 180));
  CHECK(j.at("weight").get<double>() == Approx(899 * 3.71));
  CHECK(j.at("elements").get_ref<const Json::array_t&>().size() == 6);
  CHECK(j.at("operating_point").at("feasible").get<bool>());
  CHECK(j.at("max_slope").get<double>() > j.at("slope").get<double>());
}

TEST_CASE("a slope range and several soils give an array of cases") {
  const auto r = report({"apollo-lrv", "--soil", "lunar-regolith", "--soil", "hit-lss1", "--slope",
                         "0:20:5", "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  REQUIRE(j.get_ref<const Json::array_t&>().size() == 10);
  for (const auto& c : j.get_ref<const Json::array_t&>())
    check_case(c);
  CHECK(j.at(0).at("soil").get<std::string>() == "lunar-regolith");
  CHECK(j.at(9).at("soil").get<std::string>() == "hit-lss1");
  // Drawbar pull at the slip limit falls as the slope rises.
  for (std::size_t k = 1; k < 5; ++k) {
    CHECK(j.at(k).at("totals").at("max_drawbar_pull").get<double>() <
          j.at(k - 1).at("totals").at("max_drawbar_pull").get<double>());
  }
}

TEST_CASE("a vehicle on a slope it cannot climb is reported as cannot climb") {
  const auto r = report({"apollo-lrv", "--soil", "lunar-regolith", "--slope", "40"});
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("CANNOT CLIMB"));
  CHECK(r.out.find("nan") == std::string::npos);
  CHECK(r.out.find("inf") == std::string::npos);
}

TEST_CASE("CSV has one header and a consistent column count") {
  const auto r = report({"curiosity", "--soil", "marssim-sand", "--soil", "dry-sand-lll", "--slope",
                         "0:30:10", "--format", "csv"});
  REQUIRE(r.status == 0);
  std::istringstream in(r.out);
  std::string line;
  std::vector<std::size_t> columns;
  while (std::getline(in, line)) {
    if (line.starts_with("# ")) continue;  // the context lines before the table (README)
    columns.push_back(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1);
  }
  // A row per case and one per wheel at each case (2 soils x 4 slopes x (1 + 6)).
  REQUIRE(columns.size() == 1 + 8 * 7);
  for (const auto c : columns)
    CHECK(c == columns.front());
  CHECK(columns.front() == 32);
  // The wheels' rows at each case carry the weight's normal component between them.
  std::istringstream again(r.out);
  while (std::getline(again, line) && line.starts_with("# ")) {
  }  // the context lines, then the header
  double weight = 0, slope = 0, sum = 0;
  int wheels = 0;
  const auto check_case = [&] {
    if (wheels == 0) return;
    CHECK(wheels == 6);
    CHECK(sum == Approx(weight * std::cos(slope * 3.14159265358979323846 / 180)).epsilon(1e-12));
  };
  while (std::getline(again, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ','))
      cells.push_back(cell);
    if (cells.size() > 22 && cells[22] == "vehicle") {
      check_case();
      weight = std::stod(cells[3]);
      slope = std::stod(cells[2]);
      sum = 0;
      wheels = 0;
    } else {
      REQUIRE(cells.size() > 24);
      CHECK_THAT(cells[22], Catch::Matchers::StartsWith("wheel axle"));
      sum += std::stod(cells[24]);
      ++wheels;
    }
  }
  check_case();
}

TEST_CASE("Markdown and text reports carry tables with units") {
  const auto md = report({"curiosity", "--soil", "marssim-sand", "--format", "markdown"});
  REQUIRE(md.status == 0);
  CHECK_THAT(md.out, Contains("# terramech report") && Contains("| --- |") && Contains("| N |"));
  const auto text = report({"curiosity", "--soil", "marssim-sand"});
  CHECK_THAT(text.out, Contains("Maximum climbable slope") && Contains("energy per metre") &&
                           Contains("J/m"));
}

TEST_CASE("report with -o writes the file and picks the format from its extension") {
  test_support::TempDir dir;
  const auto path = (dir.path() / "r.json").string();
  const auto r = report({"curiosity", "--soil", "marssim-sand", "-o", path});
  REQUIRE(r.status == 0);
  CHECK(r.out.empty());
  check_case(parse_json(test_support::slurp(path)));
}

TEST_CASE("every shipped vehicle on every shipped soil gives a complete report") {
  std::vector<std::string> soils;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/soils")) {
    soils.push_back(e.path().stem().string());
  }
  std::vector<std::string> args;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/vehicles")) {
    args = {e.path().stem().string(), "--slope", "0:30:15", "--format", "json"};
    for (const auto& s : soils) {
      args.push_back("--soil");
      args.push_back(s);
    }
    INFO(e.path());
    const auto r = report(args);
    REQUIRE(r.status == 0);
    const auto j = parse_json(r.out);
    CHECK(j.get_ref<const Json::array_t&>().size() == 3 * soils.size());
    for (const auto& c : j.get_ref<const Json::array_t&>())
      check_case(c);
    const auto html =
        report({e.path().stem().string(), "--soil", soils.front(), "--format", "html"});
    CHECK(html.status == 0);
  }
}

TEST_CASE("bad report input gets the one-line error") {
  const auto check = [](std::vector<std::string> args, const std::string& expected) {
    const auto r = report(std::move(args));
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_THAT(r.err, Contains(expected));
  };
  check({"rover9", "--soil", "marssim-sand"}, "VEHICLE: unknown vehicle \"rover9\"");
  check({"curiosity", "--soil", "marssim-sand", "--slope", "95"},
        "--slope: must be in [0, 80] deg");
  check({"curiosity", "--soil", "marssim-sand", "--efficiency", "1.2"}, "--efficiency: must be");
  check({"curiosity", "--soil", "marssim-sand", "--speed", "-1"}, "--speed: must be");
  check({"curiosity", "--soil", "marssim-sand", "--slip-limit", "1"}, "--slip-limit: must be");
  check({"curiosity", "--soil", "marssim-sand", "-o", "/nonexistent/dir/r.txt"},
        "-o: cannot write");
  check({"curiosity", "--soil", "marssim-sand", "--equilibrium", "global"}, "--equilibrium");
  check({"curiosity"}, "--soil is required");
  const std::vector<std::string> lrv_args{"apollo-lrv", "--soil", "lunar-regolith"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = lrv_args;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  check(with({"--uncertainty", "0"}), "--uncertainty: must be a whole number from 2 to 1000000");
  check(with({"--uncertainty", "-5"}), "--uncertainty: must be a whole number");
  check(with({"--uncertainty", "1"}), "got \"1\"");
  check(with({"--uncertainty", "ten"}), "got \"ten\"");
  check(with({"--uncertainty", "10", "--seed", "-1"}), "--seed");
  check(with({"--dimensioning", "--factor", "torque=1"}), "--factor: must be KEY=VALUE");
  check(with({"--dimensioning", "--factor", "slip=-1"}), "--factor slip");
  check(with({"--factor", "slip=0.1"}), "--factor goes with --dimensioning");
  check(with({"--seed", "3"}), "--seed goes with --uncertainty N");
  check(with({"--sampling", "monte-carlo"}), "--sampling goes with --uncertainty N");
  // A soil without uncertainty entries is an error: its bands would silently be the nominal.
  // Every shipped soil has entries (docs/soils.md), so the soil is a copy of dry-sand-lll
  // without its section.
  test_support::TempDir dir;
  const std::string shipped = test_support::slurp(kSource + "/soils/dry-sand-lll.yaml");
  const auto bare = dir.write(
      "bare.yaml",
      "id: bare\n" + shipped.substr(shipped.find("\nname:") + 1,
                                    shipped.find("uncertainty:") - shipped.find("\nname:") - 1));
  check({"apollo-lrv", "--soil", bare.string(), "--uncertainty", "10"},
        "soil \"bare\": no uncertainty entries");
}

TEST_CASE("report --model wong-reece works for every wheeled vehicle and refuses tracks") {
  for (const char* v : {"curiosity", "apollo-lrv", "lunokhod-1", "yutu"}) {
    INFO(v);
    const auto r = report({v, "--soil", "lunar-regolith", "--soil", "marssim-sand", "--slope",
                           "0:20:10", "--model", "wong-reece", "--format", "json"});
    REQUIRE(r.status == 0);
    const auto j = parse_json(r.out);
    for (const auto& c : j.get_ref<const Json::array_t&>()) {
      CHECK(c.at("model").get<std::string>() == "wong-reece");
      check_case(c);
    }
  }
  const auto tracked = report({"m113", "--soil", "dry-sand-lll", "--model", "wong-reece"});
  CHECK(tracked.status == 2);
  CHECK_THAT(tracked.err, Contains("is not wheeled"));
}

TEST_CASE("the report shows the steering figures of a vehicle that has them") {
  test_support::TempDir dir;
  const std::string body = R"(name: Test rover
source: test vehicle
gravity: mars
mass: 900 kg
locomotion: wheeled
wheels: {count: 6, diameter: 0.5 m, width: 0.4 m, per_rut: 3}
geometry: {wheelbase: 2.2 m, track_width: 2.0 m}
)";
  const auto skid =
      dir.write("skid.yaml", "id: skid\n" + body +
                                 "steering: {type: skid, lateral_resistance_coefficient: 0.5}\n");
  const auto steered =
      dir.write("steered.yaml",
                "id: steered\n" + body + "steering: {type: ackermann, max_steer_angle: 30 deg}\n");
  const auto a = report({skid.string(), "--soil", "marssim-sand", "--format", "json"});
  REQUIRE(a.status == 0);
  const auto j = parse_json(a.out);
  const auto& st = j.at("steering");
  CHECK(st.at("type").get<std::string>() == "skid");
  // On level ground: (H - R - 2 M_r/B)/W with M_r = mu_t W L/3 for three axles.
  const double w = 900 * 3.71;
  const double moment = 0.5 * w * 2.2 / 3.0;
  double h = 0.0;
  for (const auto& e : j.at("elements").get_ref<const Json::array_t&>())
    h += e.at("max_soil_thrust").get<double>();
  const auto level =
      report({skid.string(), "--soil", "marssim-sand", "--slope", "0", "--format", "json"});
  const auto lj = parse_json(level.out);
  double h0 = 0.0;
  for (const auto& e : lj.at("elements").get_ref<const Json::array_t&>())
    h0 += e.at("max_soil_thrust").get<double>();
  const double r0 = lj.at("totals").at("compaction_resistance").get<double>() +
                    lj.at("totals").at("bulldozing_resistance").get<double>();
  CHECK(st.at("skid_steering_margin").get<double>() ==
        Approx((h0 - r0 - 2 * moment / 2.0) / w).epsilon(1e-9));
  CHECK(h == Approx(h0));  // the default slope is level
  const auto b = report({steered.string(), "--soil", "marssim-sand", "--format", "json"});
  REQUIRE(b.status == 0);
  const auto bj = parse_json(b.out);
  CHECK(bj.at("steering").at("turning_radius").get<double>() ==
        Approx(2.2 / std::tan(30 * std::numbers::pi / 180) + 1.0));
  const auto text = report({steered.string(), "--soil", "marssim-sand"});
  CHECK_THAT(text.out, Contains("Steering: Ackermann, inner wheel up to 30 deg: turning radius"));
  const auto skid_text = report({skid.string(), "--soil", "marssim-sand"});
  CHECK_THAT(skid_text.out, Contains("Skid steering on level ground (mu_max 0.5): margin"));
}

TEST_CASE("a Moon vehicle gets no Mars rocks unless asked, and says so") {
  const auto r = report({"apollo-lrv", "--soil", "lunar-regolith"});
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("no rock law is given for a vehicle on moon"));
  const auto mars = report({"curiosity", "--soil", "marssim-sand"});
  REQUIRE(mars.status == 0);
  CHECK_THAT(mars.out, Contains("Mean free path among rocks (vl2"));
}

TEST_CASE("a forced slip is reported as such, with unbounded power at slip 1") {
  const auto r = report({"curiosity", "--soil", "marssim-sand", "--slip", "1", "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  CHECK(j.at("status").get<std::string>() == "forced_slip");
  CHECK(j.at("operating_point").at("forced").get<bool>());
  CHECK_FALSE(j.at("operating_point").at("feasible").get<bool>());
  CHECK(j.at("operating_point").at("power_unbounded").get<bool>());
  CHECK(j.at("operating_point").at("mechanical_power").is_null());
  CHECK(j.at("operating_point").at("net_force").get<double>() > 0.0);
  const auto text = report({"curiosity", "--soil", "marssim-sand", "--slip", "1"});
  CHECK_THAT(text.out, Contains("unbounded") && Contains("not an operating point"));
}

TEST_CASE("the report at 20 deg agrees with the maximum slope in every format") {
  // The issue's case: 20 deg "ok" at slip 0.916 beside a maximum slope of 18.83 deg.
  for (const std::string model : {"bekker", "wong-reece"}) {
    const auto r = report({"curiosity", "--soil", "marssim-sand", "--slope", "0:30:5", "--model",
                           model, "--bulldozing", "full", "--format", "json"});
    REQUIRE(r.status == 0);
    const auto cases = parse_json(r.out);
    for (const auto& c : cases.get_ref<const Json::array_t&>()) {
      INFO(model << " at " << c.at("slope").get<double>());
      const bool below = c.at("slope").get<double>() < c.at("max_slope").get<double>();
      CHECK(c.at("operating_point").at("feasible").get<bool>() == below);
      if (below) CHECK(c.at("operating_point").at("slip").get<double>() <= 0.8);
    }
  }
}

namespace {

// The Apollo LRV on the shipped lunar regolith, whose file gives the friction angle as
// 30-40 deg (plus_minus 5 deg) and the density plus or minus 40 kg/m^3 from its source, and
// class defaults for the other parameters (docs/soils.md).
test_support::RunResult lrv(std::vector<std::string> args) {
  args.insert(args.begin(), {"apollo-lrv", "--soil", "lunar-regolith", "--model", "bekker"});
  return report(std::move(args));
}

void check_band(const Json& b) {
  for (const char* q : {"p5", "p50", "p95"})
    REQUIRE(b.at(q).is_number());
  CHECK(b.at("p5").get<double>() <= b.at("p50").get<double>());
  CHECK(b.at("p50").get<double>() <= b.at("p95").get<double>());
}

}  // namespace

TEST_CASE("report --uncertainty: the JSON bands, the same for the same seed") {
  const auto a = lrv({"--slope", "5", "--uncertainty", "200", "--format", "json"});
  REQUIRE(a.status == 0);
  const Json j = parse_json(a.out);
  const Json& u = j.at("uncertainty");
  CHECK(u.at("samples").get<double>() == 200);
  CHECK(u.at("seed").get<double>() == 1);
  CHECK(u.at("method").get<std::string>() == "latin-hypercube");
  // Seven entries: the friction angle and density from the source, the rest class defaults.
  const auto& parameters = u.at("parameters").get_ref<const Json::array_t&>();
  REQUIRE(parameters.size() == 7);
  int sourced = 0;
  for (const Json& p : parameters) {
    const std::string basis = p.at("basis").get<std::string>();
    CHECK((basis == "source" || basis == "class-default"));
    if (basis == "source") {
      ++sourced;
      const std::string key = p.at("key").get<std::string>();
      CHECK((key == "density" || key == "shear.friction_angle"));
    }
  }
  CHECK(sourced == 2);
  for (const char* key : {"max_slope", "max_drawbar_pull_to_weight", "slip",
                          "torque_per_driven_wheel", "electrical_power", "energy_per_metre"}) {
    INFO(key);
    check_band(u.at(key));
  }
  // The nominal figures lie inside their bands (the parameters are symmetric about them and
  // the figures monotone in the friction angle).
  CHECK(u.at("max_slope").at("p5").get<double>() < j.at("max_slope").get<double>());
  CHECK(u.at("max_slope").at("p95").get<double>() > j.at("max_slope").get<double>());
  CHECK(u.at("cannot_climb").get<double>() ==
        u.at("status_shares").at("cannot_climb").get<double>());
  double total = 0.0;
  for (const char* s :
       {"ok", "outside_validity", "cannot_climb", "forced_slip", "tips_over", "immobilised"})
    total += u.at("status_shares").at(s).get<double>();
  CHECK(total == Approx(1.0).epsilon(1e-12));
  const auto b = lrv({"--slope", "5", "--uncertainty", "200", "--format", "json"});
  CHECK(b.out == a.out);
  const auto c = lrv({"--slope", "5", "--uncertainty", "200", "--seed", "2", "--format", "json"});
  CHECK(c.out != a.out);
  const auto mc = lrv(
      {"--slope", "5", "--uncertainty", "200", "--sampling", "monte-carlo", "--format", "json"});
  const Json mj = parse_json(mc.out);
  const Json& m = mj.at("uncertainty");
  CHECK(m.at("method").get<std::string>() == "monte-carlo");
  check_band(m.at("max_slope"));
}

TEST_CASE("report --uncertainty: the share that cannot climb on a steep slope") {
  // Above the P95 of the maximum slope nearly every sample cannot climb; below the P5 at most
  // the 5 % of samples whose maximum slope is below it (with the seven sampled parameters of
  // the lunar regolith, its tail reaches 1 deg below the P5).
  const auto probe = lrv({"--uncertainty", "100", "--format", "json"});
  REQUIRE(probe.status == 0);
  const Json pj = parse_json(probe.out);
  const Json& band = pj.at("uncertainty").at("max_slope");
  const double deg = 180.0 / 3.141592653589793;
  const double high = band.at("p95").get<double>() * deg + 1.0;
  const double low = band.at("p5").get<double>() * deg - 1.0;
  const auto steep =
      lrv({"--slope", std::to_string(high), "--uncertainty", "100", "--format", "json"});
  CHECK(parse_json(steep.out).at("uncertainty").at("cannot_climb").get<double>() >= 0.95);
  const auto gentle = lrv(
      {"--slope", std::to_string(std::max(0.0, low)), "--uncertainty", "100", "--format", "json"});
  CHECK(parse_json(gentle.out).at("uncertainty").at("cannot_climb").get<double>() <= 0.05);
}

TEST_CASE("report --uncertainty: text, Markdown and HTML show the bands") {
  const auto text = lrv({"--uncertainty", "50"});
  REQUIRE(text.status == 0);
  CHECK_THAT(text.out, Contains("Uncertainty bands, P5 / P50 / P95"));
  CHECK_THAT(text.out, Contains("50 samples (Latin hypercube, seed 1)"));
  CHECK_THAT(text.out, Contains("shear.friction_angle (uniform, +- 5 deg, on [30 deg, 40 deg])"));
  const auto md = lrv({"--uncertainty", "50", "--format", "markdown"});
  CHECK_THAT(md.out, Contains("**Uncertainty bands, P5 / P50 / P95**"));
  const auto html = lrv({"--uncertainty", "50", "--format", "html"});
  REQUIRE(html.status == 0);
  CHECK(std::count(html.out.begin(), html.out.end(), '\n') > 10);
  CHECK_THAT(html.out, Contains("<polygon class=\"band\""));
  CHECK_THAT(html.out, Contains("(shaded: P5 to P95)"));
  const auto plain = lrv({"--format", "html"});
  CHECK(plain.out.find("class=\"band\"") == std::string::npos);
}

TEST_CASE("report --dimensioning: RPAT's factors and margin on the worst case") {
  const auto r = lrv({"--slope", "0:10:5", "--dimensioning", "--format", "json"});
  REQUIRE(r.status == 0);
  const Json j = parse_json(r.out);
  REQUIRE(j.get_ref<const Json::array_t&>().size() == 3);
  const Json& d = j.at(0).at("dimensioning");
  // RPAT Table 2: T_max 25 %, T_avg 2 %, P_avg 5 %, E_spec 2 %, slip 2 %; 15 % margin.
  CHECK(d.at("factors").at("max_torque").get<double>() == 0.25);
  CHECK(d.at("factors").at("mean_torque").get<double>() == 0.02);
  CHECK(d.at("factors").at("mean_power").get<double>() == 0.05);
  CHECK(d.at("factors").at("specific_energy").get<double>() == 0.02);
  CHECK(d.at("factors").at("slip").get<double>() == 0.02);
  CHECK(d.at("factors").at("margin").get<double>() == 0.15);
  CHECK(d.at("quantile").is_null());
  // The worst case is the steepest slope's, and the design adds factor and margin.
  const Json& steepest = j.at(2).at("operating_point");
  CHECK(d.at("worst").at("max_torque").at("value").get<double>() ==
        steepest.at("torque_per_driven_wheel").get<double>());
  CHECK(d.at("worst").at("mean_power").at("value").get<double>() ==
        steepest.at("electrical_power").get<double>());
  CHECK(d.at("worst").at("slip").at("value").get<double>() == steepest.at("slip").get<double>());
  CHECK(d.at("design").at("max_torque").get<double>() ==
        Approx(1.40 * steepest.at("torque_per_driven_wheel").get<double>()).epsilon(1e-14));
  CHECK(d.at("design").at("specific_energy").get<double>() ==
        Approx(1.17 * steepest.at("energy_per_metre").get<double>()).epsilon(1e-14));
  const auto o = lrv({"--slope", "10", "--dimensioning", "--factor", "max_torque=30%", "--factor",
                      "margin=0.2", "--format", "json"});
  const Json k = parse_json(o.out);
  CHECK(k.at("dimensioning").at("factors").at("max_torque").get<double>() == Approx(0.30));
  CHECK(k.at("dimensioning").at("design").at("max_torque").get<double>() ==
        Approx(1.50 * k.at("operating_point").at("torque_per_driven_wheel").get<double>())
            .epsilon(1e-14));
  const auto text = lrv({"--slope", "10", "--dimensioning", "--uncertainty", "50"});
  CHECK_THAT(text.out, Contains("Dimensioning (RPAT Table 2)"));
  CHECK_THAT(text.out, Contains("at its P95 over the soil samples"));
  CHECK_THAT(text.out, Contains("T_max 25 %, T_avg 2 %, P_avg 5 %, E_spec 2 %, slip 2 %"));
  const auto robust =
      lrv({"--slope", "10", "--dimensioning", "--uncertainty", "50", "--format", "json"});
  const Json rj = parse_json(robust.out);
  CHECK(rj.at("dimensioning").at("quantile").get<double>() == 0.95);
  CHECK(rj.at("dimensioning").at("worst").at("max_torque").at("value").get<double>() ==
        rj.at("uncertainty").at("torque_per_driven_wheel").at("p95").get<double>());
}

TEST_CASE("report --uncertainty refuses more sampled cases than its documented bound, at once") {
  // A million Wong-Reece samples of one case ran for hours with no estimate; the bound is
  // 20000 sampled cases with Wong-Reece wheels, 10^7 with the closed form (docs/models.md,
  // section 14), and the line says how long the run would have taken. `timeout` stops the old
  // run, so that this fails instead of hanging (TERRAMECH_TEST_CLI: against another build).
  const auto timed = [](std::vector<std::string> args) {
    args.insert(args.begin(), {"30", test_support::cli_under_test(), "report"});
    args.insert(args.end(),
                {"--soil-dir", kSource + "/soils", "--vehicle-dir", kSource + "/vehicles"});
    const auto start = std::chrono::steady_clock::now();
    const auto r = run("/usr/bin/timeout", args);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(seconds < 10.0);
    return r.err;
  };
  const std::string wr = timed({"apollo-lrv", "--soil", "lunar-regolith", "--model", "wong-reece",
                                "--uncertainty", "1000000"});
  CHECK_THAT(wr, Contains("--uncertainty: 1000000 samples x 1 soil x 1 slope = 1e+06 sampled "
                          "cases would take about ") &&
                     Contains(" h on ") &&
                     Contains("; at most 2e+04 with Wong-Reece wheels (--model bekker allows "
                              "1e+07): give fewer samples, soils or slopes"));
  // 20002, over the bound: 10001 samples on two slopes (0 and 5 deg).
  CHECK_THAT(timed({"apollo-lrv", "--soil", "lunar-regolith", "--model", "wong-reece", "--slope",
                    "0:5:5", "--uncertainty", "10001"}),
             Contains("10001 samples x 1 soil x 2 slopes = 2e+04 sampled cases"));
  const std::string closed =
      timed({"apollo-lrv", "--soil", "lunar-regolith", "--soil", "hit-lss1", "--model", "bekker",
             "--slope", "0:25:5", "--uncertainty", "1000000"});
  CHECK_THAT(closed, Contains("1000000 samples x 2 soils x 6 slopes = 1.2e+07 sampled cases") &&
                         Contains("; at most 1e+07: give fewer"));
}

TEST_CASE(
    "report --uncertainty runs on every shipped soil, each range sourced, a class default or a "
    "fit") {
  // Issue 28: every shipped soil has uncertainty entries (docs/soils.md, "Uncertainty"), so
  // `report --uncertainty` works on each; 8 samples of each keep the test fast.
  std::vector<std::string> args{"curiosity", "--uncertainty", "8", "--format", "json"};
  std::vector<std::string> ids;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/soils")) {
    if (e.path().extension() != ".yaml") continue;
    ids.push_back(e.path().stem().string());
    args.insert(args.end(), {"--soil", ids.back()});
  }
  REQUIRE(ids.size() >= 31);
  const auto r = report(args);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const Json j = parse_json(r.out);
  REQUIRE(j.get_ref<const Json::array_t&>().size() == ids.size());
  for (const Json& c : j.get_ref<const Json::array_t&>()) {
    INFO(c.at("soil").get<std::string>());
    check_case(c);
    const Json& u = c.at("uncertainty");
    CHECK(u.at("samples").get<double>() == 8);
    bool has_k = false;
    for (const Json& p : u.at("parameters")) {
      const std::string basis = p.at("basis").get<std::string>();
      CHECK((basis == "source" || basis == "class-default" || basis == "fit"));
      has_k = has_k || p.at("key").get<std::string>() == "shear.shear_deformation_modulus";
    }
    CHECK(has_k);  // K, the parameter that matters most, is sampled on every soil
    CHECK(u.at("max_slope").is_object());
  }
}

TEST_CASE("report --uncertainty 200 on the README's soil") {
  // The README's main job (Curiosity on MarsSim sand) with 200 samples, the closed-form model
  // to keep it quick; the sampling line marks the class defaults.
  const auto r = report({"curiosity", "--soil", "marssim-sand", "--model", "bekker", "--slope",
                         "0:20:10", "--uncertainty", "200"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("Uncertainty: 200 samples (Latin hypercube, seed 1)"));
  CHECK_THAT(r.out,
             Contains("shear.shear_deformation_modulus (uniform, +- 0.0075 m, class default"));
  CHECK_THAT(r.out, Contains("Uncertainty bands, P5 / P50 / P95"));
}

TEST_CASE("the report's plots: a curve per slope, the asked range, the maximum slope, torque") {
  // Issue 32: one DP/W-against-slip curve for a report asked at 0-20 deg, not saying its slope;
  // slope axes to 30 deg; no mark of the maximum slope; no torque plot; warnings at the end.
  const auto r =
      report({"curiosity", "--soil", "marssim-sand", "--slope", "0:25:5", "--format", "html"});
  REQUIRE(r.status == 0);
  const std::string& html = r.out;
  for (const char* slope : {"0", "5", "10", "15", "20", "25"}) {
    INFO(slope);
    CHECK_THAT(html, Contains(std::string("data-series=\"marssim-sand at ") + slope + " deg\""));
  }
  CHECK_THAT(html, Contains("Torque per driven wheel at the operating point"));
  CHECK_THAT(html, Contains("torque [N m]"));
  // The maximum slope (21.2 deg on MarsSim sand with Wong-Reece wheels, report's own figure)
  // lies in the 0-25 deg range: marked as a vertical line of its own.
  const auto json = parse_json(
      report({"curiosity", "--soil", "marssim-sand", "--slope", "0", "--format", "json"}).out);
  const double max_deg = json.at("max_slope").get<double>() * 180.0 / std::numbers::pi;
  CHECK_THAT(html, Contains("data-series=\"maximum slope on marssim-sand: " +
                            terramech::format_number(max_deg, 3) + " deg\""));
  // The slope axis ends at 25 deg, the largest asked: no tick past it (its y ticks are DP/W < 1).
  const auto plot = html.find("Drawbar pull to weight at the slip limit against slope");
  REQUIRE(plot != std::string::npos);
  const std::string svg = html.substr(plot, html.find("</svg>", plot) - plot);
  CHECK_THAT(svg, Contains(">24</text>"));  // ticks every 2 deg
  CHECK(svg.find(">26</text>") == std::string::npos);
  CHECK(svg.find(">30</text>") == std::string::npos);
  // The warnings come under the heading, before the plots.
  const auto warning = html.find("<p class=\"warning\">");
  REQUIRE(warning != std::string::npos);
  CHECK(warning < html.find("<svg"));
}

TEST_CASE("the report page writes the vehicle's warnings once and each soil's under its name") {
  // Issue 32: the warnings stand under the title, away from their soil's section. A line every
  // soil's section gives (Curiosity's assumed pivots) is written once; a line only some give
  // (cannot climb 20 deg: lunar regolith and dry sand, not MarsSim sand, whose maximum slope is
  // 21.2 deg) stays under those soils' names, never shown as if every soil had it.
  const auto r = report({"curiosity", "--soil", "marssim-sand", "--soil", "lunar-regolith",
                         "--soil", "dry-sand-lll", "--slope", "0:20:10", "--format", "html"});
  REQUIRE(r.status == 0);
  const std::string& html = r.out;
  const auto count = [&](const std::string& needle) { return test_support::count(html, needle); };
  CHECK(count("chassis.rocker_pivot = 0 m is assumed") == 1);
  std::size_t climbs = 0;
  for (auto at = html.find("<p class=\"warning\">"); at != std::string::npos;
       at = html.find("<p class=\"warning\">", at + 1)) {
    const std::string p = html.substr(at, html.find("</p>", at) - at);
    if (p.find("cannot climb") == std::string::npos) continue;
    ++climbs;
    // Under a soil's name, and not MarsSim sand's.
    CHECK_THAT(p, Contains("<b>On "));
    CHECK(p.find("<b>On marssim-sand") == std::string::npos);
  }
  CHECK(climbs == 2);
}
