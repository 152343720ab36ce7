// `terramech report` through the real executable: the JSON contract, the other formats, and
// every shipped vehicle on every shipped soil without a crash, a NaN or an infinity.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "support.hpp"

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
    CHECK(c.has(key));
  }
  const auto& op = c["operating_point"];
  for (const char* key : {"feasible", "slip", "torque_per_driven_wheel", "mechanical_power",
                          "energy_per_metre", "shortfall"}) {
    INFO(key);
    CHECK(op.has(key));
  }
  const auto& t = c["totals"];
  for (const char* key :
       {"compaction_resistance", "bulldozing_resistance", "gravitational_resistance", "soil_thrust",
        "drawbar_pull", "drawbar_pull_to_weight"}) {
    INFO(key);
    CHECK(t.has(key));
  }
  if (c["status"].str() == "immobilised") {
    CHECK(t["drawbar_pull"].is_null());
    CHECK_FALSE(op["feasible"].boolean());
    return;
  }
  if (!op["feasible"].boolean()) {
    CHECK(op["slip"].is_null());
    CHECK(op["shortfall"].num() > 0.0);
    CHECK(c["status"].str() == "cannot_climb");
  } else {
    CHECK(op["shortfall"].num() == 0.0);
    CHECK(op["slip"].num() >= 0.0);
    CHECK(op["slip"].num() < 1.0);
  }
  double rc = 0, rb = 0, h = 0;
  for (const auto& e : c["elements"].arr()) {
    CHECK(e.has("normal_load"));
    rc += e["compaction_resistance"].num();
    rb += e["bulldozing_resistance"].num();
    h += e["soil_thrust"].num();
  }
  CHECK(t["compaction_resistance"].num() == Approx(rc).epsilon(1e-12));
  CHECK(t["bulldozing_resistance"].num() == Approx(rb).epsilon(1e-12));
  CHECK(t["soil_thrust"].num() == Approx(h).epsilon(1e-12));
}

}  // namespace

TEST_CASE("report --format json follows the contract") {
  const auto r =
      report({"curiosity", "--soil", "marssim-sand", "--slope", "10", "--format", "json"});
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  const auto j = parse_json(r.out);
  check_case(j);
  CHECK(j["vehicle"].str() == "curiosity");
  CHECK(j["slope"].num() == Approx(10 * std::numbers::pi / 180));
  CHECK(j["weight"].num() == Approx(899 * 3.71));
  CHECK(j["elements"].arr().size() == 6);
  CHECK(j["operating_point"]["feasible"].boolean());
  CHECK(j["max_slope"].num() > j["slope"].num());
}

TEST_CASE("a slope range and several soils give an array of cases") {
  const auto r = report({"apollo-lrv", "--soil", "lunar-regolith", "--soil", "hit-lss1", "--slope",
                         "0:20:5", "--format", "json"});
  REQUIRE(r.status == 0);
  const auto j = parse_json(r.out);
  REQUIRE(j.arr().size() == 10);
  for (const auto& c : j.arr())
    check_case(c);
  CHECK(j[0]["soil"].str() == "lunar-regolith");
  CHECK(j[9]["soil"].str() == "hit-lss1");
  // Drawbar pull at the slip limit falls as the slope rises.
  for (std::size_t k = 1; k < 5; ++k) {
    CHECK(j[k]["totals"]["max_drawbar_pull"].num() < j[k - 1]["totals"]["max_drawbar_pull"].num());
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
    columns.push_back(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1);
  }
  // A row per case and one per wheel at each case (2 soils x 4 slopes x (1 + 6)).
  REQUIRE(columns.size() == 1 + 8 * 7);
  for (const auto c : columns)
    CHECK(c == columns.front());
  CHECK(columns.front() == 32);
  // The wheels' rows at each case carry the weight's normal component between them.
  std::istringstream again(r.out);
  std::getline(again, line);  // header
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
    CHECK(j.arr().size() == 3 * soils.size());
    for (const auto& c : j.arr())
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
  check({"apollo-lrv", "--soil", "dry-sand-lll", "--uncertainty", "10"},
        "soil \"dry-sand-lll\": no uncertainty entries");
}

TEST_CASE("report --model wong-reece works for every wheeled vehicle and refuses tracks") {
  for (const char* v : {"curiosity", "apollo-lrv", "lunokhod-1", "yutu"}) {
    INFO(v);
    const auto r = report({v, "--soil", "lunar-regolith", "--soil", "marssim-sand", "--slope",
                           "0:20:10", "--model", "wong-reece", "--format", "json"});
    REQUIRE(r.status == 0);
    const auto j = parse_json(r.out);
    for (const auto& c : j.arr()) {
      CHECK(c["model"].str() == "wong-reece");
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
  const auto& st = j["steering"];
  CHECK(st["type"].str() == "skid");
  // On level ground: (H - R - 2 M_r/B)/W with M_r = mu_t W L/3 for three axles.
  const double w = 900 * 3.71;
  const double moment = 0.5 * w * 2.2 / 3.0;
  double h = 0.0;
  for (const auto& e : j["elements"].arr())
    h += e["max_soil_thrust"].num();
  const auto level =
      report({skid.string(), "--soil", "marssim-sand", "--slope", "0", "--format", "json"});
  const auto lj = parse_json(level.out);
  double h0 = 0.0;
  for (const auto& e : lj["elements"].arr())
    h0 += e["max_soil_thrust"].num();
  const double r0 =
      lj["totals"]["compaction_resistance"].num() + lj["totals"]["bulldozing_resistance"].num();
  CHECK(st["skid_steering_margin"].num() == Approx((h0 - r0 - 2 * moment / 2.0) / w).epsilon(1e-9));
  CHECK(h == Approx(h0));  // the default slope is level
  const auto b = report({steered.string(), "--soil", "marssim-sand", "--format", "json"});
  REQUIRE(b.status == 0);
  const auto bj = parse_json(b.out);
  CHECK(bj["steering"]["turning_radius"].num() ==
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
  CHECK(j["status"].str() == "forced_slip");
  CHECK(j["operating_point"]["forced"].boolean());
  CHECK_FALSE(j["operating_point"]["feasible"].boolean());
  CHECK(j["operating_point"]["power_unbounded"].boolean());
  CHECK(j["operating_point"]["mechanical_power"].is_null());
  CHECK(j["operating_point"]["net_force"].num() > 0.0);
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
    for (const auto& c : cases.arr()) {
      INFO(model << " at " << c["slope"].num());
      const bool below = c["slope"].num() < c["max_slope"].num();
      CHECK(c["operating_point"]["feasible"].boolean() == below);
      if (below) CHECK(c["operating_point"]["slip"].num() <= 0.8);
    }
  }
}

namespace {

// The Apollo LRV on the shipped lunar regolith, whose file gives the friction angle as
// 30-40 deg (plus_minus 5 deg) and the density plus or minus 40 kg/m^3.
test_support::RunResult lrv(std::vector<std::string> args) {
  args.insert(args.begin(), {"apollo-lrv", "--soil", "lunar-regolith", "--model", "bekker"});
  return report(std::move(args));
}

void check_band(const Json& b) {
  for (const char* q : {"p5", "p50", "p95"})
    REQUIRE(std::holds_alternative<double>(b[q].v));
  CHECK(b["p5"].num() <= b["p50"].num());
  CHECK(b["p50"].num() <= b["p95"].num());
}

}  // namespace

TEST_CASE("report --uncertainty: the JSON bands, the same for the same seed") {
  const auto a = lrv({"--slope", "5", "--uncertainty", "200", "--format", "json"});
  REQUIRE(a.status == 0);
  const Json j = parse_json(a.out);
  const Json& u = j["uncertainty"];
  CHECK(u["samples"].num() == 200);
  CHECK(u["seed"].num() == 1);
  CHECK(u["method"].str() == "latin-hypercube");
  REQUIRE(u["parameters"].arr().size() == 2);
  for (const char* key : {"max_slope", "max_drawbar_pull_to_weight", "slip",
                          "torque_per_driven_wheel", "electrical_power", "energy_per_metre"}) {
    INFO(key);
    check_band(u[key]);
  }
  // The nominal figures lie inside their bands (the parameters are symmetric about them and
  // the figures monotone in the friction angle).
  CHECK(u["max_slope"]["p5"].num() < j["max_slope"].num());
  CHECK(u["max_slope"]["p95"].num() > j["max_slope"].num());
  CHECK(u["cannot_climb"].num() == u["status_shares"]["cannot_climb"].num());
  double total = 0.0;
  for (const char* s :
       {"ok", "outside_validity", "cannot_climb", "forced_slip", "tips_over", "immobilised"})
    total += u["status_shares"][s].num();
  CHECK(total == Approx(1.0).epsilon(1e-12));
  const auto b = lrv({"--slope", "5", "--uncertainty", "200", "--format", "json"});
  CHECK(b.out == a.out);
  const auto c = lrv({"--slope", "5", "--uncertainty", "200", "--seed", "2", "--format", "json"});
  CHECK(c.out != a.out);
  const auto mc = lrv(
      {"--slope", "5", "--uncertainty", "200", "--sampling", "monte-carlo", "--format", "json"});
  const Json mj = parse_json(mc.out);
  const Json& m = mj["uncertainty"];
  CHECK(m["method"].str() == "monte-carlo");
  check_band(m["max_slope"]);
}

TEST_CASE("report --uncertainty: the share that cannot climb on a steep slope") {
  // Above the P95 of the maximum slope nearly every sample cannot climb; below the P5 none.
  const auto probe = lrv({"--uncertainty", "100", "--format", "json"});
  REQUIRE(probe.status == 0);
  const Json pj = parse_json(probe.out);
  const Json& band = pj["uncertainty"]["max_slope"];
  const double deg = 180.0 / 3.141592653589793;
  const double high = band["p95"].num() * deg + 1.0;
  const double low = band["p5"].num() * deg - 1.0;
  const auto steep =
      lrv({"--slope", std::to_string(high), "--uncertainty", "100", "--format", "json"});
  CHECK(parse_json(steep.out)["uncertainty"]["cannot_climb"].num() >= 0.95);
  const auto gentle = lrv(
      {"--slope", std::to_string(std::max(0.0, low)), "--uncertainty", "100", "--format", "json"});
  CHECK(parse_json(gentle.out)["uncertainty"]["cannot_climb"].num() == 0.0);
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
  REQUIRE(j.arr().size() == 3);
  const Json& d = j.arr()[0]["dimensioning"];
  // RPAT Table 2: T_max 25 %, T_avg 2 %, P_avg 5 %, E_spec 2 %, slip 2 %; 15 % margin.
  CHECK(d["factors"]["max_torque"].num() == 0.25);
  CHECK(d["factors"]["mean_torque"].num() == 0.02);
  CHECK(d["factors"]["mean_power"].num() == 0.05);
  CHECK(d["factors"]["specific_energy"].num() == 0.02);
  CHECK(d["factors"]["slip"].num() == 0.02);
  CHECK(d["factors"]["margin"].num() == 0.15);
  CHECK(d["quantile"].is_null());
  // The worst case is the steepest slope's, and the design adds factor and margin.
  const Json& steepest = j.arr()[2]["operating_point"];
  CHECK(d["worst"]["max_torque"]["value"].num() == steepest["torque_per_driven_wheel"].num());
  CHECK(d["worst"]["mean_power"]["value"].num() == steepest["electrical_power"].num());
  CHECK(d["worst"]["slip"]["value"].num() == steepest["slip"].num());
  CHECK(d["design"]["max_torque"].num() ==
        Approx(1.40 * steepest["torque_per_driven_wheel"].num()).epsilon(1e-14));
  CHECK(d["design"]["specific_energy"].num() ==
        Approx(1.17 * steepest["energy_per_metre"].num()).epsilon(1e-14));
  const auto o = lrv({"--slope", "10", "--dimensioning", "--factor", "max_torque=30%", "--factor",
                      "margin=0.2", "--format", "json"});
  const Json k = parse_json(o.out);
  CHECK(k["dimensioning"]["factors"]["max_torque"].num() == Approx(0.30));
  CHECK(k["dimensioning"]["design"]["max_torque"].num() ==
        Approx(1.50 * k["operating_point"]["torque_per_driven_wheel"].num()).epsilon(1e-14));
  const auto text = lrv({"--slope", "10", "--dimensioning", "--uncertainty", "50"});
  CHECK_THAT(text.out, Contains("Dimensioning (RPAT Table 2)"));
  CHECK_THAT(text.out, Contains("at its P95 over the soil samples"));
  CHECK_THAT(text.out, Contains("T_max 25 %, T_avg 2 %, P_avg 5 %, E_spec 2 %, slip 2 %"));
  const auto robust =
      lrv({"--slope", "10", "--dimensioning", "--uncertainty", "50", "--format", "json"});
  const Json rj = parse_json(robust.out);
  CHECK(rj["dimensioning"]["quantile"].num() == 0.95);
  CHECK(rj["dimensioning"]["worst"]["max_torque"]["value"].num() ==
        rj["uncertainty"]["torque_per_driven_wheel"]["p95"].num());
}
