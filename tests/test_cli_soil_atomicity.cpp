// The soil database under crashes and contention, through the real executable: rename and
// import are all or nothing, killed edits leave no temporary files for long, a symlinked soil
// is edited through its link, and a held lock gives a bounded wait and a one-line error.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <thread>

#include "support.hpp"

using test_support::run;
using test_support::slurp;
using test_support::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string kCli = test_support::cli_under_test();
const fs::path kSoils = fs::path(TERRAMECH_SOURCE_DIR) / "soils";

// Completes an interrupted edit, as the next edit does first (reads never do).
void reopen(const fs::path& dir) {
  const auto r = run(kCli, {"soil", "recover", "--soil-dir", dir.string()});
  INFO(r.err);
  REQUIRE(r.status == 0);
}

// The shipped database as one CSV, for imports.
std::string shipped_csv() {
  const auto r = run(kCli, {"soil", "export", "--format", "csv", "--soil-dir", kSoils.string()});
  REQUIRE(r.status == 0);
  return r.out;
}

std::size_t shipped_count() {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(kSoils))
    n += e.path().extension() == ".yaml";
  return n;
}

// Runs with the test hook TERRAMECH_FAILPOINT (the process ends there, as if killed).
int run_until(const std::string& point, const std::vector<std::string>& args) {
  return run(kCli, args, {"TERRAMECH_FAILPOINT=" + point}).status;
}

}  // namespace

TEST_CASE("a rename interrupted at any step leaves the old soil or the new one, never both") {
  for (const std::string point : {"after-stage", "after-journal", "after-step-1", "after-step-2"}) {
    INFO(point);
    TempDir dir;
    fs::copy_file(kSoils / "dry-sand-lll.yaml", dir.path() / "dry-sand-lll.yaml");
    CHECK(run_until(point, {"soil", "rename", "dry-sand-lll", "moved", "--soil-dir",
                            dir.path().string()}) == 70);
    reopen(dir.path());
    const auto ids = test_support::soil_ids_in(dir.path());
    if (point == "after-stage") {
      CHECK(ids == std::vector<std::string>{"dry-sand-lll"});
    } else {
      CHECK(ids == std::vector<std::string>{"moved"});
    }
    CHECK(test_support::leftovers_in(dir.path()).empty());
    CHECK(run(kCli, {"soil", "validate", dir.path().string()}).status == 0);
  }
}

TEST_CASE("an import interrupted at any step imports every soil or none") {
  const std::string csv = shipped_csv();
  const std::size_t all = shipped_count();
  for (const std::string point : {"after-stage", "after-journal", "after-step-1", "after-step-7"}) {
    INFO(point);
    TempDir dir;
    fs::create_directory(dir.path() / "db");
    const auto file = dir.write("soils.csv", csv);
    const fs::path db = dir.path() / "db";
    CHECK(run_until(point, {"soil", "import", file.string(), "--soil-dir", db.string()}) == 70);
    reopen(db);
    CHECK(test_support::soil_ids_in(db).size() == (point == "after-stage" ? 0 : all));
    CHECK(test_support::leftovers_in(db).empty());
  }
}

TEST_CASE("renames and imports killed at random moments are all or nothing") {
  std::mt19937 random(20261216);
  std::uniform_int_distribution<int> delay_us(0, 6000);
  int killed = 0;
  for (int k = 0; k < 120; ++k) {
    TempDir dir;
    fs::copy_file(kSoils / "dry-sand-lll.yaml", dir.path() / "dry-sand-lll.yaml");
    const pid_t pid = test_support::spawn(
        kCli, {"soil", "rename", "dry-sand-lll", "moved", "--soil-dir", dir.path().string()});
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(random)));
    ::kill(pid, SIGKILL);
    killed += test_support::wait_for(pid) == 128 + SIGKILL;
    reopen(dir.path());
    CHECK(test_support::soil_ids_in(dir.path()).size() == 1);
    CHECK(test_support::leftovers_in(dir.path()).empty());
  }
  const std::string csv = shipped_csv();
  const std::size_t all = shipped_count();
  for (int k = 0; k < 40; ++k) {
    TempDir dir;
    fs::create_directory(dir.path() / "db");
    const auto file = dir.write("soils.csv", csv);
    const fs::path db = dir.path() / "db";
    const pid_t pid =
        test_support::spawn(kCli, {"soil", "import", file.string(), "--soil-dir", db.string()});
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(random) * 3));
    ::kill(pid, SIGKILL);
    killed += test_support::wait_for(pid) == 128 + SIGKILL;
    reopen(db);
    const std::size_t n = test_support::soil_ids_in(db).size();
    INFO("imported " << n << " of " << all);
    CHECK((n == 0 || n == all));
    const auto left = test_support::leftovers_in(db);
    for (const auto& name : left)
      UNSCOPED_INFO("left behind: " << name);
    CHECK(left.empty());
  }
  CHECK(killed > 30);
}

TEST_CASE("temporary files of killed edits are removed under the lock, nothing else is") {
  TempDir dir;
  fs::copy_file(kSoils / "dry-sand-lll.yaml", dir.path() / "dry-sand-lll.yaml");
  for (const char* name : {".dry-sand-lll.yaml.Ab12Cd", ".moved.yaml.stage.Xy34Zw",
                           ".dry-sand-lll.yaml.4242.123456.tmp", ".terramech.journal.Qw12Er",
                           // the journal's temporary file, as the atomic-write helper names it
                           // (io/atomic_file.cpp: "." + the target's name + ".terramech-XXXXXX"),
                           // and as it named it before
                           "..terramech.journal.terramech-Rt56Yu", "..terramech.journal.Rt56Yu",
                           ".dry-sand-lll.yaml.terramech-Ab12Cd"}) {
    dir.write(name, "stale");
  }
  dir.write(".keep-me", "mine");
  dir.write("notes.tmp", "mine");
  const auto r =
      run(kCli, {"soil", "set", "dry-sand-lll", "notes=edited", "--soil-dir", dir.path().string()});
  REQUIRE(r.status == 0);
  CHECK(test_support::leftovers_in(dir.path()) == std::vector<std::string>{".keep-me"});
  CHECK(slurp(dir.path() / "notes.tmp") == "mine");
}

TEST_CASE("soil set on a symlinked soil edits the file it names, the link stays") {
  TempDir dir;
  fs::create_directory(dir.path() / "db");
  fs::create_directory(dir.path() / "elsewhere");
  const fs::path real = dir.path() / "elsewhere" / "dry-sand-lll.yaml";
  fs::copy_file(kSoils / "dry-sand-lll.yaml", real);
  const std::string before = slurp(real);
  const fs::path link = dir.path() / "db" / "dry-sand-lll.yaml";
  fs::create_symlink(real, link);
  const auto r = run(kCli, {"soil", "set", "dry-sand-lll", "notes=edited through the link",
                            "--soil-dir", (dir.path() / "db").string()});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(fs::is_symlink(link));
  CHECK_THAT(slurp(real), Catch::Matchers::Contains("edited through the link"));
  // The backup is the previous text, not a copy of the link.
  std::vector<fs::path> backups;
  for (const auto& e : fs::directory_iterator(dir.path() / "db" / ".backup"))
    backups.push_back(e.path());
  REQUIRE(backups.size() == 1);
  CHECK(!fs::is_symlink(backups.front()));
  CHECK(slurp(backups.front()) == before);
  CHECK(fs::directory_iterator(dir.path() / "elsewhere") != fs::directory_iterator());
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir.path() / "elsewhere"))
    files += e.is_regular_file();
  CHECK(files == 1);
}

TEST_CASE("a held lock makes an edit wait --wait seconds, then exit 2 naming the holder") {
  TempDir dir;
  fs::copy_file(kSoils / "dry-sand-lll.yaml", dir.path() / "dry-sand-lll.yaml");
  const fs::path lock = dir.path() / ".terramech.lock";
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX) == 0);
  const std::string pid = std::to_string(::getpid());
  REQUIRE(::write(fd, pid.data(), pid.size()) == static_cast<ssize_t>(pid.size()));
  const std::string before = slurp(dir.path() / "dry-sand-lll.yaml");
  // A child that outlives 20 s is killed by its alarm (before the fix it waited for ever).
  const auto start = std::chrono::steady_clock::now();
  TempDir out;
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::alarm(20);
    test_support::exec_child(kCli,
                             {"soil", "set", "dry-sand-lll", "notes=x", "--wait", "0.5",
                              "--soil-dir", dir.path().string()},
                             (out.path() / "out").c_str(), (out.path() / "err").c_str(), {});
  }
  const int status = test_support::wait_for(child);
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  ::close(fd);
  const std::string err = slurp(out.path() / "err");
  INFO(err);
  CHECK(status == 2);
  CHECK(took.count() >= 0.5);
  CHECK(took.count() < 10.0);
  CHECK(slurp(out.path() / "out").empty());
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  CHECK_THAT(err, Catch::Matchers::Contains("is locked by process " + pid));
  CHECK(slurp(dir.path() / "dry-sand-lll.yaml") == before);
}

TEST_CASE("a lock file that is a dangling symbolic link creates nothing outside the database") {
  TempDir dir;
  fs::create_directory(dir.path() / "db");
  fs::copy_file(kSoils / "dry-sand-lll.yaml", dir.path() / "db" / "dry-sand-lll.yaml");
  const fs::path outside = dir.path() / "outside.txt";
  fs::create_symlink(outside, dir.path() / "db" / ".terramech.lock");
  const auto r = run(
      kCli, {"soil", "set", "dry-sand-lll", "notes=x", "--soil-dir", (dir.path() / "db").string()});
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_THAT(r.err, Catch::Matchers::Contains("the lock file is a symbolic link"));
  CHECK(!fs::exists(fs::symlink_status(outside)));
}
