// One CLI (issue 16): every result command takes --format and -o alike; -o's extension picks
// the format, an unknown extension or one that contradicts --format is refused with exit 2 and
// nothing written; the calculators' CSV is one rectangular table whose numbers read back
// exactly as the JSON's; text shows round-off as 0; a parse error points at its command's help.
#include <catch2/catch.hpp>

#include <numbers>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <set>
#include <sstream>

#include "support.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using test_support::Json;
using test_support::parse_json;
using test_support::run;
using test_support::slurp;
using test_support::TempDir;

namespace {

const std::string kCli = TERRAMECH_CLI;
const std::string kSource = TERRAMECH_SOURCE_DIR;
const std::string kSoils = kSource + "/soils";

test_support::RunResult cli(std::vector<std::string> args) {
  args.push_back("--soil-dir");
  args.push_back(kSoils);
  return run(kCli, args);
}

const std::vector<std::string> kWheel{"wheel",   "--soil",  "marssim-sand", "--diameter", "0.5 m",
                                      "--width", "0.4 m",   "--load",       "500 N",      "--body",
                                      "mars",    "--model", "bekker"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The rows of a CSV without its # lines, split at commas.
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ','))
      cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

double number(const std::string& s) {
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  REQUIRE(r.ptr == s.data() + s.size());
  return v;
}

}  // namespace

TEST_CASE("wheel and track write CSV: one rectangular table that reads back as the JSON") {
  for (const auto& base :
       {with(kWheel, {"--slip", "0:0.4:0.1"}),
        std::vector<std::string>{"track", "--soil", "marssim-sand", "--length", "1 m", "--width",
                                 "0.3 m", "--load", "2 kN", "--slip", "0:0.4:0.1"}}) {
    INFO(base.front());
    const auto csv = cli(with(base, {"--format", "csv"}));
    REQUIRE(csv.status == 0);
    CHECK(csv.err.empty());
    CHECK_THAT(csv.out, StartsWith("# terramech " + base.front()));
    const auto rows = csv_rows(csv.out);
    REQUIRE(rows.size() == 6);  // header and 5 slips
    for (const auto& r : rows)
      CHECK(r.size() == rows.front().size());
    CHECK(rows[0][0] == "slip");
    const auto json = parse_json(cli(with(base, {"--format", "json"})).out);
    const auto& points = json.at("points");
    for (std::size_t k = 1; k < rows.size(); ++k) {
      CHECK(number(rows[k][0]) == points.at(k - 1).at("slip").get<double>());
      for (std::size_t c = 1; c < rows[0].size(); ++c) {
        // The header is key_unit; the JSON key is the part before the SI unit.
        const std::string& h = rows[0][c];
        std::string key = h;
        bool degrees = false;  // angles in degrees in the CSV, radians in the JSON
        for (const char* unit : {"_N_m", "_deg", "_m", "_N", "_Pa"}) {
          const std::string u = unit;
          if (key.size() > u.size() && key.ends_with(u)) {
            key.resize(key.size() - u.size());
            degrees = u == "_deg";
            break;
          }
        }
        INFO(h);
        const auto& v = points.at(k - 1).contains(key) ? points.at(k - 1).at(key) : json.at(key);
        if (v.is_null()) {
          CHECK(rows[k][c].empty());
        } else {
          // exactly: the CSV round-trips (an angle is the JSON's radians times 180/pi)
          CHECK(number(rows[k][c]) == v.get<double>() * (degrees ? 180.0 / std::numbers::pi : 1.0));
        }
      }
    }
  }
}

TEST_CASE("with -o the format follows the extension and nothing else goes to stdout") {
  TempDir dir;
  const auto json = dir.path() / "w.json";
  auto r = cli(with(kWheel, {"-o", json.string()}));
  REQUIRE(r.status == 0);
  CHECK(r.out.empty());
  CHECK(parse_json(slurp(json)).at("model").get<std::string>() == "bekker");
  const auto csv = dir.path() / "c.csv";
  r = cli({"curve", "--soil", "marssim-sand", "--diameter", "0.5", "--width", "0.4", "--load",
           "500", "--model", "bekker", "--body", "mars", "-o", csv.string()});
  REQUIRE(r.status == 0);
  CHECK_THAT(slurp(csv),
             StartsWith("# terramech curve: ") && Contains("\nload_N,slip,drawbar_pull_N,"));
  const auto mfp = dir.path() / "m.json";
  r = run(kCli, {"mfp", "--vehicle", "curiosity", "--vehicle-dir", kSource + "/vehicles", "-o",
                 mfp.string()});
  REQUIRE(r.status == 0);
  CHECK(r.out.empty());
  CHECK(parse_json(slurp(mfp)).contains("mean_free_path"));
}

TEST_CASE("an unknown -o extension, or one that contradicts --format, is exit 2 and no file") {
  TempDir dir;
  const std::vector<std::vector<std::string>> commands{
      kWheel,
      {"report", "curiosity", "--soil", "marssim-sand", "--vehicle-dir", kSource + "/vehicles"},
      {"curve", "--soil", "marssim-sand", "--diameter", "0.5", "--width", "0.4", "--load", "500"},
      {"mfp", "--vehicle", "curiosity", "--vehicle-dir", kSource + "/vehicles"},
  };
  for (const auto& c : commands) {
    INFO(c.front());
    const auto xlsx = dir.path() / "x.xlsx";
    const auto call = [&](std::vector<std::string> args) {
      return c.front() == "mfp" ? run(kCli, args) : cli(args);
    };
    auto r = call(with(c, {"-o", xlsx.string()}));
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Contains("unknown extension \".xlsx\""));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(xlsx));
    const auto csv = dir.path() / "x.csv";
    r = call(with(c, {"--format", "json", "-o", csv.string()}));
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Contains("but --format is json"));
    CHECK_FALSE(std::filesystem::exists(csv));
  }
  const auto r = cli(with(kWheel, {"--format", "xml"}));
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("must be text, json, csv or html, got \"xml\""));
  CHECK_THAT(r.err, Contains("see terramech wheel --help"));
}

TEST_CASE("text shows round-off as 0") {
  // A towed wheel on hard-packed soil at slip 0 has zero thrust: drawbar pull is exactly minus
  // the resistances, and no 1e-13 is printed for a figure that is zero.
  const auto r = cli(with(kWheel, {"--slip", "0"}));
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, !Contains("e-1"));
  const auto wr = cli({"wheel", "--soil", "marssim-sand", "--diameter", "0.5 m", "--width", "0.4 m",
                       "--load", "500 N", "--body", "mars", "--slip", "0.2"});
  REQUIRE(wr.status == 0);
  CHECK_THAT(wr.out, Contains("vertical force residual  0 -"));
}

TEST_CASE("a parse error points at the help of its own command") {
  auto r = cli({"soil", "list", "--format", "xx"});
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("(see terramech soil list --help)"));
  r = cli({"drive", "curiosity"});
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("(see terramech drive --help)"));
  r = run(kCli, {"--bogus"});
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("(see terramech --help)"));
}

TEST_CASE("soil and vehicle lists take --format and -o like the rest") {
  TempDir dir;
  const auto soils = dir.path() / "soils.json";
  auto r = cli({"soil", "list", "-o", soils.string()});
  REQUIRE(r.status == 0);
  CHECK(r.out.empty());
  const auto all = parse_json(slurp(soils));
  CHECK(all.get_ref<const Json::array_t&>().size() > 10);
  const std::string vehicles = kSource + "/vehicles";
  r = run(kCli, {"vehicle", "list", "--vehicle-dir", vehicles, "--format", "csv"});
  REQUIRE(r.status == 0);
  const auto rows = csv_rows(r.out);
  REQUIRE(rows.size() > 3);
  CHECK(rows[0][0] == "id");
  r = run(kCli, {"vehicle", "list", "--vehicle-dir", vehicles, "--format", "json"});
  REQUIRE(r.status == 0);
  const auto list = parse_json(r.out);
  CHECK(list.get_ref<const Json::array_t&>().size() + 1 == rows.size());
  bool curiosity = false;
  for (const auto& v : list.get_ref<const Json::array_t&>())
    curiosity = curiosity || (v.at("id").get<std::string>() == "curiosity" &&
                              v.at("mass").get<double>() == 899.0);
  CHECK(curiosity);
}

TEST_CASE("soil subcommands take exactly their words") {
  // `soil show A B` used to show A and ignore B.
  auto r = cli({"soil", "show", "marssim-sand", "lunar-regolith"});
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Contains("see terramech soil show --help"));
  r = cli({"soil", "rename", "marssim-sand"});
  CHECK(r.status == 2);
  r = run(kCli, {"soil", "show", "--help"});
  CHECK_THAT(r.out, Contains("  ID "));
  CHECK_THAT(r.out, !Contains("args"));
}

TEST_CASE("text tables fit 100 columns, a slope range keeps the per-element tables") {
  // The Wong-Reece wheel's slip table was 330 characters wide.
  const auto wheel = cli({"wheel", "--soil", "marssim-sand", "--diameter", "0.5 m", "--width",
                          "0.4 m", "--load", "500 N", "--body", "mars", "--slip", "0:0.4:0.2"});
  REQUIRE(wheel.status == 0);
  const auto report = cli({"report", "curiosity", "--soil", "marssim-sand", "--slope", "0:20:10",
                           "--vehicle-dir", kSource + "/vehicles"});
  REQUIRE(report.status == 0);
  for (const std::string& text : {wheel.out, report.out}) {
    std::istringstream in(text);
    std::string line;
    // Past the title and inputs (up to the first empty line), lines with two leading spaces
    // are table lines; warnings and paragraphs may be longer.
    bool past_inputs = false;
    while (std::getline(in, line)) {
      past_inputs = past_inputs || line.empty();
      if (past_inputs && line.starts_with("  ") && !line.starts_with("  warning")) {
        CHECK(line.size() <= 100);
      }
    }
  }
  for (const char* slope : {"0 deg", "10 deg", "20 deg"})
    CHECK_THAT(report.out, Contains(std::string("Elements at ") + slope));
  CHECK_THAT(report.out, !Contains("e-1"));  // round-off shows as 0
}

TEST_CASE("one spelling per unit in every CSV header: torque_N_m, and angles in _deg") {
  // Issue 27, point 7: `wheel` wrote torque_N_m, `curve`, `report` and `drive` torque_Nm.
  TempDir dir;
  const std::string dem = (dir.path() / "site.tif").string();
  REQUIRE(run(kCli, {"terrain", "generate", "--size", "8m", "--resolution", "10cm", "--rms", "1cm",
                     "-o", dem})
              .status == 0);
  const std::vector<std::vector<std::string>> commands = {
      {"wheel", "--soil", "marssim-sand", "--diameter", "0.5", "--width", "0.4", "--load", "300",
       "--slip", "0.2"},
      {"curve", "--soil", "marssim-sand", "--diameter", "0.5", "--width", "0.4", "--load", "300"},
      {"report", "curiosity", "--soil", "marssim-sand", "--slope", "5"},
      {"drive", "curiosity", "--terrain", dem, "--soil", "marssim-sand", "--start", "3,4",
       "--heading", "0", "--distance", "20cm", "--model", "bekker"}};
  for (auto args : commands) {
    args.insert(args.end(), {"--format", "csv"});
    const auto r = run(kCli, args);
    INFO(args.front() << ": " << r.err);
    REQUIRE(r.status == 0);
    std::istringstream in(r.out);
    std::string line;
    while (std::getline(in, line) && line.rfind('#', 0) == 0) {
    }
    int torques = 0;
    std::istringstream header(line);
    for (std::string column; std::getline(header, column, ',');) {
      INFO(column);
      CHECK(column.find("_Nm") == std::string::npos);
      // Angles in degrees in every CSV (README, "Formats"); radians only in the JSON.
      CHECK(column.find("_rad") == std::string::npos);
      for (const char* angle : {"slope", "roll", "pitch", "yaw", "angle"}) {
        if (column.find(angle) != std::string::npos) {
          CHECK(column.size() > 4);
          CHECK(column.compare(column.size() - 4, 4, "_deg") == 0);
        }
      }
      if (column.find("torque") != std::string::npos) {
        ++torques;
        CHECK(column.size() > 4);
        CHECK(column.compare(column.size() - 4, 4, "_N_m") == 0);
      }
    }
    CHECK(torques > 0);
  }
}

TEST_CASE("every element carries one label in every format: wheel axle A rut R, both from 1") {
  // Issue 27, point 7: wheels were numbered from 0 in the JSON and from 1 in the CSV and text,
  // and the traverse's were "wheel 1" ... "wheel 6" where the report's were by axle and rut.
  // Curiosity has six wheels, three to a rut (vehicles/curiosity.yaml: per_rut 3).
  const std::set<std::string> labels{"wheel axle 1 rut 1", "wheel axle 2 rut 1",
                                     "wheel axle 3 rut 1", "wheel axle 1 rut 2",
                                     "wheel axle 2 rut 2", "wheel axle 3 rut 2"};
  const auto column = [](std::string label) {
    std::replace(label.begin(), label.end(), ' ', '_');
    return label;
  };
  const std::vector<std::string> report{"report",       "curiosity", "--soil",
                                        "marssim-sand", "--slope",   "5"};
  const auto json = run(kCli, with(report, {"--format", "json"}));
  REQUIRE(json.status == 0);
  std::set<std::string> seen;
  const Json doc = parse_json(json.out);  // kept: a range-for does not extend a temporary's life
  for (const Json& e : doc.at("elements")) {
    const std::string label = e.at("label").get<std::string>();
    // The JSON's axle and rut count from 0; the label from 1.
    CHECK(label == "wheel axle " + std::to_string(e.at("axle").get<int>() + 1) + " rut " +
                       std::to_string(e.at("rut").get<int>() + 1));
    seen.insert(label);
  }
  CHECK(seen == labels);
  for (const char* format : {"csv", "text", "html"}) {
    const auto r = run(kCli, with(report, {"--format", format}));
    REQUIRE(r.status == 0);
    for (const auto& label : labels)
      CHECK_THAT(r.out, Contains(label));
  }

  TempDir dir;
  const std::string dem = (dir.path() / "site.tif").string();
  REQUIRE(run(kCli, {"terrain", "generate", "--size", "8m", "--resolution", "10cm", "--rms", "1cm",
                     "-o", dem})
              .status == 0);
  const std::vector<std::string> drive{
      "drive",   "curiosity", "--terrain", dem, "--soil",     "marssim-sand",
      "--start", "3,4",       "--heading", "0", "--distance", "20cm"};
  const auto d = run(kCli, with(drive, {"--format", "json"}));
  INFO(d.err);
  REQUIRE(d.status == 0);
  std::set<std::string> wheels;
  const Json steps = parse_json(d.out).at("steps");
  for (const Json& w : steps.at(0).at("wheels")) {
    const std::string label = w.at("label").get<std::string>();
    CHECK(label == "wheel axle " + std::to_string(w.at("axle").get<int>() + 1) + " rut " +
                       std::to_string(w.at("rut").get<int>() + 1));
    wheels.insert(label);
  }
  CHECK(wheels == labels);
  const auto csv = run(kCli, with(drive, {"--format", "csv"}));
  REQUIRE(csv.status == 0);
  const std::size_t start = csv.out.find("\nt_s,") + 1;  // past the # context lines
  const std::string header = csv.out.substr(start, csv.out.find('\n', start) - start);
  for (const auto& label : labels)
    CHECK_THAT(header, Contains(column(label) + "_torque_N_m"));
  for (const char* format : {"text", "html"}) {
    const auto r = run(kCli, with(drive, {"--format", format}));
    REQUIRE(r.status == 0);
    for (const auto& label : labels)
      CHECK_THAT(r.out, Contains(label));
  }
}

TEST_CASE("an output's extension picks its format whatever its case") {
  // Issue 27, point 7: `-o r.JSON` was refused as an unknown extension; rasters took `.TIF`.
  TempDir dir;
  const auto json_file = dir.path() / "r.JSON";
  const auto csv_file = dir.path() / "r.Csv";
  REQUIRE(run(kCli, {"report", "curiosity", "--soil", "marssim-sand", "-o", json_file.string()})
              .status == 0);
  CHECK_NOTHROW(parse_json(slurp(json_file)));
  REQUIRE(run(kCli, {"soil", "list", "-o", csv_file.string()}).status == 0);
  CHECK_THAT(slurp(csv_file), StartsWith("# terramech soil list: ") && Contains("\nid,name,"));
  const auto clash = run(kCli, {"soil", "list", "--format", "json", "-o", csv_file.string()});
  CHECK(clash.status == 2);
  CHECK_THAT(clash.err, Contains("is csv, but --format is json"));
}
