// File safety through the real executable: ids never lead out of the soil database, outputs
// replace only what they should (atomically, keeping permissions, links and devices), and no
// run overwrites one of its own inputs.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "support.hpp"

using test_support::run;
using test_support::slurp;
using test_support::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string kCli = test_support::cli_under_test();
const fs::path kSource = TERRAMECH_SOURCE_DIR;

// Exit 2, one line on standard error, nothing on standard output.
void check_refused(const test_support::RunResult& r, const std::string& expected) {
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_THAT(r.err, Catch::Matchers::Contains(expected));
}

// A soil database `db/` with one soil, beside a file `victim.yaml` that no command may touch.
struct Beside {
  TempDir root;
  fs::path db = root.path() / "db";
  fs::path victim = root.path() / "victim.yaml";
  std::string victim_text;
  Beside() {
    fs::create_directory(db);
    fs::copy_file(kSource / "soils" / "dry-sand-lll.yaml", db / "dry-sand-lll.yaml");
    victim_text = slurp(kSource / "soils" / "lete-sand.yaml");
    std::ofstream(victim, std::ios::binary) << victim_text;
  }
};

test_support::RunResult report_to(const std::string& output,
                                  const std::string& vehicle = "apollo-lrv") {
  return run(kCli, {"report", vehicle, "--soil", "lunar-regolith", "--soil-dir",
                    (kSource / "soils").string(), "--vehicle-dir", (kSource / "vehicles").string(),
                    "-o", output});
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("soil ids are names: no soil command reaches outside the database") {
  Beside b;
  const std::string d = b.db.string();
  const std::string abs = (b.root.path() / "victim").string();
  const std::vector<std::vector<std::string>> calls = {
      {"soil", "remove", "../victim", "--soil-dir", d},
      {"soil", "remove", abs, "--soil-dir", d},
      {"soil", "show", "../victim", "--soil-dir", d},
      {"soil", "show", "../victim", "--format", "yaml", "--soil-dir", d},
      {"soil", "set", "../victim", "notes=x", "--soil-dir", d},
      {"soil", "rename", "../victim", "moved", "--soil-dir", d},
      {"soil", "rename", "dry-sand-lll", "../victim2", "--soil-dir", d},
      {"soil", "diff", "../victim", "dry-sand-lll", "--soil-dir", d},
      {"soil", "remove", "..", "--soil-dir", d},
      {"wheel", "--soil", "..", "--diameter", "0.5", "--width", "0.2", "--load", "1000",
       "--soil-dir", d},
  };
  for (const auto& args : calls) {
    INFO(args[1] << " " << args[2]);
    check_refused(run(kCli, args), "id");
  }
  CHECK(slurp(b.victim) == b.victim_text);
  CHECK(names_in(b.root.path()) == std::vector<std::string>{"db", "victim.yaml"});
  CHECK(names_in(b.db) == std::vector<std::string>{"dry-sand-lll.yaml"});
}

TEST_CASE("report VEHICLE: an id stays in the vehicle directory, a path is still a path") {
  TempDir dir;
  const fs::path vehicles = dir.path() / "vehicles";
  fs::create_directory(vehicles);
  fs::copy_file(kSource / "vehicles" / "yutu.yaml", dir.path() / "yutu.yaml");
  const std::string soils = (kSource / "soils").string();
  check_refused(run(kCli, {"report", "..", "--soil", "lunar-regolith", "--soil-dir", soils,
                           "--vehicle-dir", vehicles.string()}),
                "VEHICLE: vehicle id \"..\"");
  const auto by_path = run(kCli, {"report", (dir.path() / "yutu.yaml").string(), "--soil",
                                  "lunar-regolith", "--soil-dir", soils});
  CHECK(by_path.status == 0);
}

TEST_CASE("an output (-o) replaces a regular file atomically and keeps its permissions") {
  TempDir dir;
  const fs::path out = dir.path() / "report.txt";
  std::ofstream(out) << "old\n";
  ::chmod(out.c_str(), 0640);
  std::ofstream(dir.path() / "report.txt.tmp") << "not ours\n";  // must survive
  const auto r = report_to(out.string());
  REQUIRE(r.status == 0);
  CHECK(r.out.empty());
  CHECK_THAT(slurp(out), Catch::Matchers::Contains("apollo-lrv"));
  struct stat st {};
  REQUIRE(::stat(out.c_str(), &st) == 0);
  CHECK((st.st_mode & 07777) == 0640);
  CHECK(slurp(dir.path() / "report.txt.tmp") == "not ours\n");
  CHECK(names_in(dir.path()) == std::vector<std::string>{"report.txt", "report.txt.tmp"});
}

TEST_CASE("an output (-o) refuses a read-only file and leaves it as it was") {
  TempDir dir;
  const fs::path out = dir.path() / "report.txt";
  std::ofstream(out) << "keep\n";
  ::chmod(out.c_str(), 0444);
  check_refused(report_to(out.string()), "read-only");
  CHECK(slurp(out) == "keep\n");
  CHECK(names_in(dir.path()) == std::vector<std::string>{"report.txt"});
}

TEST_CASE(
    "an output (-o) through a symbolic link replaces the file it names, the link stays a link") {
  TempDir dir;
  const fs::path real = dir.path() / "real.txt";
  const fs::path link = dir.path() / "link.txt";
  std::ofstream(real) << "old\n";
  fs::create_symlink(real, link);
  const auto r = report_to(link.string());
  REQUIRE(r.status == 0);
  CHECK(fs::is_symlink(link));
  CHECK_THAT(slurp(real), Catch::Matchers::Contains("apollo-lrv"));
  CHECK(names_in(dir.path()) == std::vector<std::string>{"link.txt", "real.txt"});
  const fs::path dangling = dir.path() / "dangling.txt";
  fs::create_symlink(dir.path() / "nowhere" / "x.txt", dangling);
  check_refused(report_to(dangling.string()), "symbolic link to nothing");
}

TEST_CASE(
    "an output (-o) on a device writes into it: /dev/stdout, and /dev/full fails with exit 2") {
  const auto r = report_to("/dev/stdout");
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Catch::Matchers::Contains("apollo-lrv"));
  check_refused(report_to("/dev/full"), "-o: cannot write \"/dev/full\"");
  const auto st = fs::status("/dev/null");
  REQUIRE(report_to("/dev/null").status == 0);
  CHECK(fs::status("/dev/null").type() == st.type());
}

TEST_CASE("no run overwrites one of its inputs") {
  TempDir dir;
  const fs::path study = dir.path() / "study.yaml";
  fs::copy_file(kSource / "examples" / "studies" / "lunar-wheel-sizing.yaml", study);
  const std::string study_text = slurp(study);
  const fs::path vehicle = dir.path() / "apollo-lrv.yaml";
  fs::copy_file(kSource / "vehicles" / "apollo-lrv.yaml", vehicle);
  const std::string vehicle_text = slurp(vehicle);
  const std::string vehicles = (kSource / "vehicles").string();
  const std::string soils = (kSource / "soils").string();
  check_refused(run(kCli, {"synth", study.string(), "-o", study.string(), "--vehicle-dir", vehicles,
                           "--soil-dir", soils}),
                "is an input of this run");
  CHECK(slurp(study) == study_text);
  check_refused(report_to(vehicle.string(), vehicle.string()), "is an input of this run");
  CHECK(slurp(vehicle) == vehicle_text);
  // The same file under another name (a hard link) is still the input.
  const fs::path other = dir.path() / "other-name.yaml";
  fs::create_hard_link(vehicle, other);
  check_refused(report_to(other.string(), vehicle.string()), "is an input of this run");
  CHECK(slurp(vehicle) == vehicle_text);
  // A soil file named by id is an input too.
  fs::create_directory(dir.path() / "soils");
  const fs::path soil = dir.path() / "soils" / "lunar-regolith.yaml";
  fs::copy_file(kSource / "soils" / "lunar-regolith.yaml", soil);
  const std::string soil_text = slurp(soil);
  check_refused(
      run(kCli, {"report", "apollo-lrv", "--soil", "lunar-regolith", "--soil-dir",
                 (dir.path() / "soils").string(), "--vehicle-dir", vehicles, "-o", soil.string()}),
      "is an input of this run");
  CHECK(slurp(soil) == soil_text);
  check_refused(
      run(kCli, {"synth", study.string(), "--sweep", "wheels.diameter=0.3:0.6/2", "--sweep-output",
                 study.string(), "--vehicle-dir", vehicles, "--soil-dir", soils}),
      "is an input of this run");
  CHECK(slurp(study) == study_text);
}

TEST_CASE("a failed write to standard output (a full disk) is exit 2 with one line") {
  const std::string soils = (kSource / "soils").string();
  const std::string vehicles = (kSource / "vehicles").string();
  const std::vector<std::vector<std::string>> calls = {
      {"wheel", "--soil", "dry-sand-lll", "--diameter", "0.5", "--width", "0.2", "--load", "1000",
       "--soil-dir", soils},
      {"report", "apollo-lrv", "--soil", "lunar-regolith", "--soil-dir", soils, "--vehicle-dir",
       vehicles},
      {"synth", (kSource / "examples" / "studies" / "lunar-wheel-sizing.yaml").string(),
       "--vehicle-dir", vehicles, "--soil-dir", soils},
      {"soil", "list", "--soil-dir", soils},
      {"soil", "export", "--format", "csv", "--soil-dir", soils},
      {"vehicle", "list", "--vehicle-dir", vehicles}};
  for (const auto& args : calls) {
    INFO(args[0] << " " << args[1]);
    TempDir dir;
    const auto err = dir.path() / "err";
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) test_support::exec_child(kCli, args, "/dev/full", err.c_str(), {});
    CHECK(test_support::wait_for(pid) == 2);
    const std::string e = slurp(err);
    CHECK(std::count(e.begin(), e.end(), '\n') == 1);
    CHECK_THAT(e, Catch::Matchers::Contains("cannot write standard output"));
  }
}
