// Campaigns (docs/campaigns.md): the statistics against their published definitions, the file's
// checks, and the runs: the same rows from any number of threads, from a task run alone and
// after an interruption; a design that cannot climb the sites fails as too steep, one on gentle
// sites always arrives.

#include <catch2/catch.hpp>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "support.hpp"
#include "terramech/app/campaign.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"

using namespace terramech;
using test_support::TempDir;

namespace {

const std::string kSource = TERRAMECH_SOURCE_DIR;

// Curiosity on 16 m sites at 10 cm, from (4, 4) to (12, 12): at least its wheel reach (2.3 m)
// and a cell inside the edge. `rms` and `hurst` make the sites gentle or steep.
std::string campaign_text(const std::string& id, const std::string& rms, double hurst, int count,
                          const std::string& vehicles = "[curiosity]") {
  return "id: " + id + "\nsites: {count: " + std::to_string(count) +
         ", seed: 3, size: 16 m, resolution: 10 cm, rms: " + rms +
         ", hurst: " + std::to_string(hurst) + "}\nvehicles: " + vehicles +
         "\nsoils: [marssim-sand]\n"
         "task: {route: {from: [4 m, 4 m], to: [12 m, 12 m]}, drive: true}\n";
}

app::Campaign campaign_of(const std::string& text) {
  return app::campaign_from_text(text, "test.yaml", kSource);
}

std::vector<app::CampaignRow> run_all(const app::Campaign& c, unsigned threads) {
  std::vector<std::size_t> tasks;
  for (std::size_t k = 0; k < app::task_count(c); ++k)
    tasks.push_back(k);
  std::vector<app::CampaignRow> rows;
  app::run_campaign(c, tasks, threads, [&](const app::CampaignRow& r) { rows.push_back(r); });
  return rows;
}

std::string csv_of(const std::vector<app::CampaignRow>& rows) {
  std::string s = app::campaign_csv_header();
  for (const app::CampaignRow& r : rows)
    s += app::campaign_csv_line(r);
  return s;
}

std::string error_of(const std::string& text) {
  try {
    (void)campaign_of(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("the Wilson interval is Newcombe's (1998) Table II, method 3") {
  // Newcombe, "Two-sided confidence intervals for the single proportion: comparison of seven
  // methods", Statistics in Medicine 17 (1998) 857-872, Table II, the score method without
  // continuity correction, to the four decimals printed.
  const auto check = [](std::size_t r, std::size_t n, double lo, double hi) {
    const std::array<double, 2> w = app::wilson_interval(r, n);
    INFO(r << "/" << n);
    CHECK(w[0] == Approx(lo).margin(5e-5));
    CHECK(w[1] == Approx(hi).margin(5e-5));
  };
  check(81, 263, 0.2553, 0.3662);
  check(15, 148, 0.0624, 0.1605);
  check(0, 20, 0.0, 0.1611);
  check(1, 29, 0.0061, 0.1718);
  // At r = 0 the upper limit is z^2 / (n + z^2) exactly.
  const double z2 = 1.959963984540054 * 1.959963984540054;
  CHECK(app::wilson_interval(0, 20)[1] == Approx(z2 / (20.0 + z2)).epsilon(1e-12));
}

TEST_CASE("the Wilson interval holds the estimate, stays in [0, 1] and narrows with trials") {
  for (std::size_t n = 1; n <= 200; n += 7) {
    for (std::size_t r = 0; r <= n; ++r) {
      const std::array<double, 2> w = app::wilson_interval(r, n);
      const double p = static_cast<double>(r) / static_cast<double>(n);
      REQUIRE(0.0 <= w[0]);
      REQUIRE(w[0] <= p);
      REQUIRE(p <= w[1]);
      REQUIRE(w[1] <= 1.0);
      // All successes: the upper limit is 1 exactly; none: the lower is 0.
      if (r == n) REQUIRE(w[1] == 1.0);
      if (r == 0) REQUIRE(w[0] == 0.0);
      // Ten times the trials at the same rate: a narrower interval.
      const std::array<double, 2> wide = app::wilson_interval(10 * r, 10 * n);
      REQUIRE(wide[1] - wide[0] < w[1] - w[0]);
    }
  }
}

TEST_CASE("quantiles are Hyndman and Fan's type 7") {
  // Hyndman and Fan (1996), "Sample quantiles in statistical packages", definition 7:
  // h = (n - 1) p + 1, Q = x[floor h] + (h - floor h)(x[floor h + 1] - x[floor h]). For 1..10:
  // p = 0.05 gives h = 1.45, Q = 1.45; p = 0.5, 5.5; p = 0.95, 9.55.
  std::vector<double> x;
  for (int k = 10; k >= 1; --k)
    x.push_back(k);  // unsorted on purpose
  const auto q = app::quantiles(x);
  REQUIRE(q);
  CHECK(q->p5 == Approx(1.45).epsilon(1e-14));
  CHECK(q->p50 == Approx(5.5).epsilon(1e-14));
  CHECK(q->p95 == Approx(9.55).epsilon(1e-14));
  const auto one = app::quantiles({7.0});
  REQUIRE(one);
  CHECK((one->p5 == 7.0 && one->p50 == 7.0 && one->p95 == 7.0));
  CHECK_FALSE(app::quantiles({}));
}

TEST_CASE("a campaign file's errors name the file, the line and the key") {
  const std::string good = campaign_text("c", "2 mm", 0.8, 2);
  REQUIRE(error_of(good).empty());
  // The shipped example loads: 20 tasks.
  CHECK(app::task_count(
            app::load_campaign(kSource + "/examples/campaigns/curiosity-on-craters.yaml")) == 20);
  // A misspelt site option, with the one meant.
  std::string bad = good;
  bad.replace(bad.find("rms:"), 4, "rmss:");
  CHECK_THAT(error_of(bad), Catch::Contains("test.yaml:2") && Catch::Contains("sites.rmss") &&
                                Catch::Contains("rms"));
  CHECK_THAT(error_of("id: c\nsites: {count: 0}\nvehicles: [curiosity]\nsoils: [marssim-sand]\n"
                      "task: {route: {from: [4 m, 4 m], to: [12 m, 12 m]}}\n"),
             Catch::Contains("test.yaml:2") && Catch::Contains("sites.count") &&
                 Catch::Contains("1 to 1000000"));
  CHECK_THAT(error_of("id: c\nsites: {count: 2}\nvehicles: [no-such-rover]\nsoils: "
                      "[marssim-sand]\ntask: {route: {from: [4 m, 4 m], to: [12 m, 12 m]}}\n"),
             Catch::Contains("test.yaml:3") && Catch::Contains("vehicles") &&
                 Catch::Contains("no-such-rover"));
  CHECK_THAT(error_of("id: c\nsites: {count: 2}\nvehicles: [curiosity]\nsoils: [marssim-sand]\n"
                      "task: {route: {from: [4 m], to: [12 m, 12 m]}}\n"),
             Catch::Contains("task.route.from") && Catch::Contains("[X, Y]"));
  CHECK_THAT(
      error_of("id: c\nsites: {count: 2, rms: 10 parsecs}\nvehicles: [curiosity]\n"
               "soils: [marssim-sand]\ntask: {route: {from: [4 m, 4 m], to: [12 m, 12 m]}}\n"),
      Catch::Contains("test.yaml:2") && Catch::Contains("rms"));
  // Task values are checked when the file is read, at their line: a goal off the 16 m site, a
  // time step without a unit that is one.
  std::string off = good;
  off.replace(off.find("[12 m, 12 m]"), 12, "[12 m, 17 m]");
  CHECK_THAT(error_of(off), Catch::Contains("test.yaml:5") && Catch::Contains("task.route.to") &&
                                Catch::Contains("16"));
  std::string dt = good;
  dt.replace(dt.find("drive: true"), 11, "drive: {dt: 3 furlongs}");
  CHECK_THAT(error_of(dt), Catch::Contains("task.drive.dt"));
  CHECK_THAT(error_of("id: c\nsites: {count: 2}\nvehicles: [curiosity]\nsoils: [marssim-sand]\n"
                      "task: {}\n"),
             Catch::Contains("task") && Catch::Contains("route"));
}

TEST_CASE(
    "a design on gentle sites always arrives, one that cannot climb them fails as too steep") {
  // 2 mm RMS on 16 m: slopes of a fraction of a degree. 1.5 m RMS with H = 0.9: slopes far past
  // Curiosity's maximum on marssim-sand (the report's), every way out of the start.
  const app::Campaign gentle = campaign_of(campaign_text("gentle", "2 mm", 0.8, 4));
  const std::vector<app::CampaignRow> g = run_all(gentle, 2);
  const std::vector<app::DesignSummary> gs = app::summarize(gentle, g);
  REQUIRE(gs.size() == 1);
  CHECK(gs[0].successes == 4);
  CHECK(gs[0].tasks == 4);
  CHECK(gs[0].failures.empty());
  for (const app::CampaignRow& r : g) {
    CHECK(r.status == "arrived");
    // About the 11.3 m diagonal, and an energy both planned and driven.
    CHECK(r.distance > 10.5);
    CHECK(r.distance < 13.0);
    CHECK(r.energy > 0.0);
    CHECK(r.planned_energy > 0.0);
    CHECK(std::abs(r.energy / r.planned_energy - 1.0) < 0.1);
  }
  const app::Campaign steep = campaign_of(campaign_text("steep", "1.5 m", 0.9, 4));
  const std::vector<app::DesignSummary> ss = app::summarize(steep, run_all(steep, 2));
  CHECK(ss[0].successes == 0);
  CHECK(ss[0].failures == std::map<std::string, std::size_t>{{"too steep", 4}});
  CHECK_FALSE(ss[0].energy);
  CHECK(ss[0].interval[0] == 0.0);
}

TEST_CASE("sites with soil-map rules: one soil everywhere gives the soils list's rows") {
  // 16 m sites of 6 cm RMS: Curiosity crosses every one on MarsSim sand (its maximum slope is
  // over 20 deg). The same sites under a map whose rules put WES heavy clay on every slope
  // above 0 deg (Curiosity's maximum slope on it: 2.7 deg, `report`) stop it on every one.
  const TempDir dir;
  dir.write("one.yaml", "default: marssim-sand\n");
  dir.write("clay.yaml",
            "default: marssim-sand\nrules:\n  - soil: heavy-clay-wes-25\n    slope_above: 0 deg\n");
  const auto text = [](const std::string& soils, const std::string& map) {
    return "id: m\nsites: {count: 3, seed: 3, size: 16 m, resolution: 10 cm, rms: 6 cm, hurst: "
           "0.8" +
           map + "}\nvehicles: [curiosity]\n" + soils +
           "task: {route: {from: [4 m, 4 m], to: [12 m, 12 m]}, drive: true}\n";
  };
  const auto load = [&](const std::string& t) {
    return app::campaign_from_text(t, "m.yaml", dir.path());
  };
  const app::Campaign listed = load(text("soils: [marssim-sand]\n", ""));
  const app::Campaign one = load(text("", ", soil_map: one.yaml"));
  const app::Campaign clay = load(text("", ", soil_map: clay.yaml"));
  CHECK(app::task_count(one) == 3);  // one design per vehicle: the map gives the soils
  REQUIRE(one.soils == std::vector<std::string>{"map:one.yaml"});
  const std::vector<app::CampaignRow> a = run_all(listed, 2);
  std::vector<app::CampaignRow> b = run_all(one, 2);
  REQUIRE(b.size() == 3);
  for (app::CampaignRow& r : b) {
    CHECK(r.soil == "map:one.yaml");
    CHECK(r.status == "arrived");
    r.soil = "marssim-sand";
  }
  CHECK(csv_of(a) == csv_of(b));
  const std::vector<app::CampaignRow> c = run_all(clay, 2);
  const std::vector<app::DesignSummary> cs = app::summarize(clay, c);
  REQUIRE(cs.size() == 1);
  CHECK(cs[0].soil == "map:clay.yaml");
  CHECK(cs[0].successes == 0);
  for (const app::CampaignRow& r : c) {
    INFO("task " << r.task << ": " << r.status << ", " << r.reason << ": " << r.detail);
    CHECK(r.status == "no route");
    CHECK((r.reason == "too steep" || r.reason == "side slope"));
  }
  // The map and a list of soils are two answers to one question: refused, at the line.
  CHECK_THAT(error_of(text("soils: [marssim-sand]\n",
                           ", soil_map: " + (dir.path() / "one.yaml").string())),
             Catch::Contains("test.yaml:4") && Catch::Contains("soils") &&
                 Catch::Contains("sites.soil_map"));
  // The key spelt both ways: refused, not the second taken.
  CHECK_THAT(error_of(text("", ", soil_map: " + (dir.path() / "one.yaml").string() +
                                   ", soil-map: " + (dir.path() / "clay.yaml").string())),
             Catch::Contains("test.yaml:2") && Catch::Contains("give it once"));
  // A rules file that names a soil not in the database, at the sites' line.
  dir.write("bad.yaml", "default: no-such-soil\n");
  CHECK_THAT(error_of(text("", ", soil_map: " + (dir.path() / "bad.yaml").string())),
             Catch::Contains("test.yaml:2") && Catch::Contains("no-such-soil"));
}

TEST_CASE("a campaign's rows are the same from one thread, two, and a task run alone") {
  const app::Campaign c =
      campaign_of(campaign_text("two", "10 cm", 0.8, 3, "[curiosity, perseverance]"));
  REQUIRE(app::task_count(c) == 6);
  const std::vector<app::CampaignRow> one = run_all(c, 1);
  const std::vector<app::CampaignRow> two = run_all(c, 2);
  CHECK(csv_of(one) == csv_of(two));
  REQUIRE(one.size() == 6);
  for (std::size_t k = 0; k < one.size(); ++k) {
    CHECK(one[k].success());  // measured: every task arrives, so the drive's figures are compared
    CHECK(one[k].task == k);
    // Site-major order: both vehicles on the same site seed.
    CHECK(one[k].site_seed == app::site_seed(c, k / 2));
    CHECK(one[k].vehicle == (k % 2 == 0 ? "curiosity" : "perseverance"));
  }
  CHECK(app::campaign_csv_line(app::run_campaign_task(c, 3)) == app::campaign_csv_line(one[3]));
  // The worst task of a design: the failure that got least far, else the success of most
  // energy (made up rows: a no route at 0 m is worse than a stop at 4.9 m).
  std::vector<app::CampaignRow> made = one;
  for (app::CampaignRow& r : made) {
    r.status = "arrived";
    r.energy = 100.0 + static_cast<double>(r.task);
  }
  CHECK(app::summarize(c, made)[0].worst == 4);  // curiosity: tasks 0, 2, 4; 4 used most
  made[2].status = "stuck";
  made[2].distance = 4.9;
  CHECK(app::summarize(c, made)[0].worst == 2);
  made[4].status = "no route";
  made[4].distance = 0.0;
  CHECK(app::summarize(c, made)[0].worst == 4);
  CHECK_THROWS_WITH(app::run_campaign_task(c, 6), Catch::Contains("0 to 5"));
  // A task's own page is the drive page of the drive its row came from: the same energy and
  // distance, the 3-D view of its site.
  const std::string page = app::campaign_task_page(c, 3).text;
  CHECK(page.find("<title>terramech drive: perseverance") != std::string::npos);
  CHECK(page.find("<tr data-quantity=\"energy\"><th>energy</th><td>" +
                  format_number(one[3].energy) + " J</td>") != std::string::npos);
  CHECK(page.find("<tr data-quantity=\"distance\"><th>distance</th><td>" +
                  format_number(one[3].distance) + " m along the ground") != std::string::npos);
  CHECK(page.find("terramech-view") != std::string::npos);
  CHECK_THROWS_WITH(app::campaign_task_page(c, 6), Catch::Contains("0 to 5"));
}

TEST_CASE("the rows file reads back to the same rows and the same summary") {
  const app::Campaign c = campaign_of(campaign_text("back", "10 cm", 0.8, 3));
  const std::vector<app::CampaignRow> rows = run_all(c, 2);
  const TempDir dir;
  const auto path = dir.write("rows.csv", csv_of(rows));
  const std::vector<app::CampaignRow> read = app::read_campaign_csv(path);
  CHECK(csv_of(read) == csv_of(rows));
  CHECK(app::rendered(app::campaign_document(c, read, "json")) ==
        app::rendered(app::campaign_document(c, rows, "json")));
  // The page: the success bars (one SVG) and a histogram per design (one more).
  const std::string page = app::campaign_document(c, rows, "html").text;
  CHECK(page.find("Success rate by design") != std::string::npos);
  std::size_t svgs = 0;
  for (std::size_t at = page.find("<svg"); at != std::string::npos; at = page.find("<svg", at + 1))
    ++svgs;
  const bool any_arrived =
      std::any_of(rows.begin(), rows.end(), [](const app::CampaignRow& r) { return r.success(); });
  CHECK(svgs == (any_arrived ? 2U : 1U));
  CHECK(page.find("nan") == std::string::npos);
  // A failure's detail with commas, quotes and a newline reads back as written (the newline
  // a space), and its numbers to the last bit.
  app::CampaignRow odd = rows.front();
  odd.status = "stuck";
  odd.reason = "soil thrust";
  odd.detail = "at x = 1, y = 2: \"no slip\" balances\nthe load";
  odd.energy = 0.1 + 0.2;
  const auto odd_path =
      dir.write("odd.csv", app::campaign_csv_header() + app::campaign_csv_line(odd));
  const std::vector<app::CampaignRow> odd_read = app::read_campaign_csv(odd_path);
  REQUIRE(odd_read.size() == 1);
  CHECK(odd_read[0].detail == "at x = 1, y = 2: \"no slip\" balances the load");
  CHECK(odd_read[0].energy == 0.1 + 0.2);
  CHECK(odd_read[0].reason == "soil thrust");
  // A line cut short (an interrupted write) is dropped; a changed header is refused.
  const auto cut = dir.write("cut.csv", csv_of(rows) + "3,1234,curi");
  CHECK(app::read_campaign_csv(cut).size() == rows.size());
  const auto other = dir.write("other.csv", "a,b\n1,2\n");
  CHECK_THROWS_WITH(app::read_campaign_csv(other),
                    Catch::Contains("other.csv:1") && Catch::Contains("header"));
}

TEST_CASE("terramech campaign --only, --csv and --resume after a kill give the same rows") {
  const TempDir dir;
  const auto file =
      dir.write("c.yaml", campaign_text("cli", "10 cm", 0.8, 4, "[curiosity, perseverance]"));
  const std::string cli = test_support::cli_under_test();
  const auto full = dir.path() / "full.csv";
  const auto whole = test_support::run(
      cli, {"campaign", file.string(), "--csv", full.string(), "--format", "json"});
  REQUIRE(whole.status == 0);
  const std::string expected = test_support::slurp(full);
  const auto summary = test_support::parse_json(whole.out);
  CHECK(summary.at("tasks").get<double>() == 8.0);
  CHECK(summary.at("by_design").size() == 2);
  // Row K alone: the same line.
  const auto only = dir.path() / "only.csv";
  REQUIRE(test_support::run(cli, {"campaign", file.string(), "--only", "5", "--csv", only.string()})
              .status == 0);
  std::istringstream lines(expected);
  std::string line, row5;
  for (int k = 0; k <= 6 && std::getline(lines, line); ++k)
    if (k == 6) row5 = line + "\n";
  CHECK(test_support::slurp(only) == app::campaign_csv_header() + row5);
  // Task K's page in HTML: its drive or route page, nothing else written; with --csv refused.
  const auto page = dir.path() / "task5.html";
  REQUIRE(test_support::run(cli, {"campaign", file.string(), "--only", "5", "-o", page.string()})
              .status == 0);
  const std::string html = test_support::slurp(page);
  CHECK((html.find("<title>terramech drive:") != std::string::npos ||
         html.find("<title>terramech route:") != std::string::npos));
  const auto paged = test_support::run(cli, {"campaign", file.string(), "--only", "5", "--format",
                                             "html", "--csv", (dir.path() / "no.csv").string()});
  CHECK(paged.status == 2);
  CHECK_THAT(paged.err, Catch::Contains("writes the task's page, not its row"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "no.csv"));
  // Killed after two rows, then resumed: the same file.
  const auto part = dir.path() / "part.csv";
  const pid_t pid = test_support::spawn(
      cli, {"campaign", file.string(), "--threads", "1", "--csv", part.string()});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    const std::string now = test_support::slurp(part);
    if (std::count(now.begin(), now.end(), '\n') >= 3) break;
    REQUIRE(std::chrono::steady_clock::now() < deadline);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  (void)test_support::wait_for(pid);
  const std::string killed = test_support::slurp(part);
  CHECK(killed.size() < expected.size());
  CHECK(expected.starts_with(killed.substr(0, killed.rfind('\n') + 1)));
  // Without --resume the rows file is not touched.
  const auto refused = test_support::run(cli, {"campaign", file.string(), "--csv", part.string()});
  CHECK(refused.status == 2);
  CHECK_THAT(refused.err, Catch::Contains("--resume"));
  CHECK(test_support::slurp(part) == killed);
  // --only belongs to a rows file of its own, not to a resumed one.
  const auto both = test_support::run(
      cli, {"campaign", file.string(), "--csv", part.string(), "--resume", "--only", "1"});
  CHECK(both.status == 2);
  CHECK_THAT(both.err, Catch::Contains("--only") && Catch::Contains("--resume"));
  CHECK(test_support::slurp(part) == killed);
  // A half-written line after the kill is dropped on resume.
  std::ofstream(part, std::ios::app) << "7,99,half";
  const auto resumed = test_support::run(
      cli, {"campaign", file.string(), "--csv", part.string(), "--resume", "--format", "json"});
  REQUIRE(resumed.status == 0);
  CHECK(test_support::slurp(part) == expected);
  CHECK(test_support::parse_json(resumed.out) == summary);
}
