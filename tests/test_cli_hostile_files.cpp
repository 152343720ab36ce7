// The tool's own files as hostile input, and writes that are never half done (issue 26): a soil
// directory's journal replays only its own steps and never from a read, `-o` through /proc is
// the real file, reads never write into the database, stale temporary files are cleaned, every
// write, fsync and rename of the writers can fail without losing anything, and a failure is one
// line whatever was said before it.
#include <catch2/catch.hpp>

#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "support.hpp"

using test_support::run;
using test_support::slurp;
using test_support::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string kCli = test_support::cli_under_test();
const fs::path kSoils = fs::path(TERRAMECH_SOURCE_DIR) / "soils";
const fs::path kVehicles = fs::path(TERRAMECH_SOURCE_DIR) / "vehicles";

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// A journal as the soil database writes it: per step "kind\0from\0to\0", then "end\0".
void write_journal(const fs::path& db, const std::vector<std::array<std::string, 3>>& steps) {
  std::string text;
  for (const auto& step : steps) {
    for (const auto& field : step) {
      text += field;
      text += '\0';
    }
  }
  text += "end";
  text += '\0';
  std::ofstream(db / ".terramech.journal", std::ios::binary) << text;
}

// A database with one soil, beside a victim file outside it.
struct Site {
  TempDir dir;
  fs::path db = dir.path() / "db";
  fs::path victim = dir.path() / "victim" / "important.txt";
  Site() {
    fs::create_directories(db);
    fs::create_directories(victim.parent_path());
    fs::copy_file(kSoils / "dry-sand-lll.yaml", db / "dry-sand-lll.yaml");
    std::ofstream(victim) << "precious\n";
  }
};

}  // namespace

TEST_CASE("a journal step outside the database is never replayed, by a read or by an edit") {
  // Issue 26, item 1: the reproducer, and the other two attacks it names (replace a file
  // elsewhere with one the directory ships; copy a file from elsewhere into the directory).
  Site site;
  const std::string db = site.db.string();
  const fs::path shipped = site.db / "payload.txt";
  std::ofstream(shipped) << "attacker's\n";
  const std::vector<std::vector<std::array<std::string, 3>>> journals = {
      {{{"remove", site.victim.string(), ""}}},
      {{{"move", shipped.string(), site.victim.string()}}},
      {{{"move", site.victim.string(), (site.db / "stolen.yaml").string()}}},
      {{{"backup", site.victim.string(), (site.db / ".backup/x.1.yaml").string()}}},
      {{{"remove", "../victim/important.txt", ""}}},
      {{{"move", ".payload.txt.stage.Ab12Cd", "dry-sand-lll.yaml"}}},
      {{{"remove", ".terramech.lock", ""}}},
      // a valid step first: nothing is done when a later one is refused
      {{{"remove", "dry-sand-lll.yaml", ""}}, {{"remove", site.victim.string(), ""}}},
  };
  for (const auto& steps : journals) {
    INFO(steps.front()[0] << " " << steps.front()[1] << " " << steps.back()[1]);
    write_journal(site.db, steps);
    for (const std::vector<std::string>& read :
         {std::vector<std::string>{"soil", "validate", db},
          std::vector<std::string>{"soil", "list", "--soil-dir", db},
          std::vector<std::string>{"soil", "show", "dry-sand-lll", "--soil-dir", db},
          std::vector<std::string>{"soil", "export", "--soil-dir", db},
          std::vector<std::string>{"soil", "diff", "dry-sand-lll", "dry-sand-lll", "--soil-dir",
                                   db}}) {
      const auto r = run(kCli, read);
      INFO(read[1] << ": " << r.err);
      CHECK(r.status == 0);
      CHECK(r.err.find("interrupted edit") != std::string::npos);  // recovery is pending
      CHECK(lines(r.err) == 1);
      CHECK(fs::exists(site.db / ".terramech.journal"));
    }
    for (const std::vector<std::string>& edit :
         {std::vector<std::string>{"soil", "recover", "--soil-dir", db},
          std::vector<std::string>{"soil", "set", "dry-sand-lll", "notes=x", "--soil-dir", db}}) {
      const auto r = run(kCli, edit);
      INFO(edit[1] << ": " << r.err);
      CHECK(r.status == 2);
      CHECK(lines(r.err) == 1);
      CHECK(r.err.find(".terramech.journal") != std::string::npos);
      CHECK(r.out.empty());
    }
    CHECK(slurp(site.victim) == "precious\n");
    CHECK(slurp(shipped) == "attacker's\n");
    CHECK(test_support::soil_ids_in(site.db) == std::vector<std::string>{"dry-sand-lll"});
    CHECK(slurp(site.db / "dry-sand-lll.yaml") == slurp(kSoils / "dry-sand-lll.yaml"));
  }
}

TEST_CASE("a journal's backup of a symlinked soil keeps the link, not the file it names") {
  Site site;
  fs::create_symlink(site.victim, site.db / "evil.yaml");
  write_journal(site.db, {{{"backup", "evil.yaml", ".backup/evil.1.yaml"}}});
  const auto r = run(kCli, {"soil", "recover", "--soil-dir", site.db.string()});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("completed an interrupted edit") != std::string::npos);
  CHECK(fs::is_symlink(site.db / ".backup" / "evil.1.yaml"));
  CHECK(!fs::exists(site.db / ".terramech.journal"));
  // A .backup that is a link to elsewhere is refused.
  Site other;
  fs::create_directories(other.dir.path() / "elsewhere");
  fs::create_directory_symlink(other.dir.path() / "elsewhere", other.db / ".backup");
  write_journal(other.db, {{{"backup", "dry-sand-lll.yaml", ".backup/dry-sand-lll.1.yaml"}}});
  const auto refused = run(kCli, {"soil", "recover", "--soil-dir", other.db.string()});
  CHECK(refused.status == 2);
  CHECK(lines(refused.err) == 1);
  CHECK(fs::is_empty(other.dir.path() / "elsewhere"));
}

TEST_CASE("a journal of an older version (absolute paths in the directory) is still completed") {
  Site site;
  const fs::path db = fs::canonical(site.db);
  std::ofstream(db / ".moved.yaml.stage.Ab12Cd") << slurp(kSoils / "dry-sand-lll.yaml");
  write_journal(
      db, {{{"backup", (db / "dry-sand-lll.yaml").string(),
             (db / ".backup" / "dry-sand-lll.1766000000.yaml").string()}},
           {{"move", (db / ".moved.yaml.stage.Ab12Cd").string(), (db / "moved.yaml").string()}},
           {{"remove", (db / "dry-sand-lll.yaml").string(), ""}}});
  // A read leaves it pending.
  CHECK(run(kCli, {"soil", "list", "--soil-dir", db.string()}).status == 0);
  CHECK(test_support::soil_ids_in(db) == std::vector<std::string>{"dry-sand-lll"});
  const auto r = run(kCli, {"soil", "recover", "--soil-dir", db.string()});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(test_support::soil_ids_in(db) == std::vector<std::string>{"moved"});
  CHECK(fs::exists(db / ".backup" / "dry-sand-lll.1766000000.yaml"));
  CHECK(test_support::leftovers_in(db).empty());
}

TEST_CASE("an output through /proc writes the real file atomically and keeps its checks") {
  // Issue 26, item 3: `-o /proc/.../out.json` wrote in place, without truncation.
  TempDir dir;
  const fs::path out = fs::canonical(dir.path()) / "out.json";
  std::ofstream(out) << std::string(20000, 'x');
  const std::string via_proc = "/proc/self/root" + out.string();
  const auto r = run(kCli, {"soil", "list", "--format", "json", "-o", via_proc});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_NOTHROW(test_support::parse_json(slurp(out)));
  // A read-only file is refused through /proc as it is directly.
  fs::permissions(out, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  const std::string before = slurp(out);
  const auto refused = run(kCli, {"soil", "list", "--format", "json", "-o", via_proc});
  CHECK(refused.status == 2);
  CHECK(refused.err.find("read-only") != std::string::npos);
  CHECK(slurp(out) == before);
  // A new file through /proc is written too, and /dev/stdout is still a stream.
  const fs::path fresh = fs::canonical(dir.path()) / "new.csv";
  CHECK(run(kCli, {"soil", "list", "--format", "csv", "-o", "/proc/self/root" + fresh.string()})
            .status == 0);
  CHECK(slurp(fresh).find("\nid,name,") != std::string::npos);  // after the # line
  const auto streamed = run(kCli, {"soil", "list", "--format", "csv", "-o", "/dev/stdout"});
  CHECK(streamed.status == 0);
  CHECK(streamed.out.find("\nid,name,") != std::string::npos);
}

TEST_CASE("soil show, list and export never write into the database") {
  // Issue 26, item 4: `soil export --format yaml -o db/dry-sand-lll.yaml` left it invalid.
  Site site;
  const std::string db = site.db.string();
  const std::string original = slurp(site.db / "dry-sand-lll.yaml");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"soil", "export", "--format", "yaml", "-o",
                                 db + "/dry-sand-lll.yaml", "--soil-dir", db},
        std::vector<std::string>{"soil", "show", "dry-sand-lll", "--format", "yaml", "-o",
                                 db + "/copy.yaml", "--soil-dir", db},
        std::vector<std::string>{"soil", "list", "--format", "csv", "-o", db + "/list.csv",
                                 "--soil-dir", db},
        std::vector<std::string>{"soil", "export", "--format", "csv", "-o", db + "/.backup/x.csv",
                                 "--soil-dir", db}}) {
    const auto r = run(kCli, args);
    INFO(args[1] << " " << args[5] << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("soil database") != std::string::npos);
  }
  CHECK(slurp(site.db / "dry-sand-lll.yaml") == original);
  CHECK(test_support::soil_ids_in(site.db) == std::vector<std::string>{"dry-sand-lll"});
  CHECK(run(kCli, {"soil", "validate", db}).status == 0);
  // Through a symbolic link to the database too.
  fs::create_directory_symlink(site.db, site.dir.path() / "alias");
  const auto r =
      run(kCli, {"soil", "export", "--format", "yaml", "-o",
                 (site.dir.path() / "alias" / "dry-sand-lll.yaml").string(), "--soil-dir", db});
  CHECK(r.status == 2);
  CHECK(slurp(site.db / "dry-sand-lll.yaml") == original);
}

TEST_CASE("an output cleans the temporary files that killed writers left beside it") {
  // Issue 26, item 6: a killed `-o` left `.out.csv.terramech-XXXXXX` forever.
  TempDir dir;
  const fs::path out = dir.path() / "out.csv";
  // A writer killed before its rename leaves its temporary file.
  const auto killed = run(kCli, {"soil", "list", "--format", "csv", "-o", out.string()},
                          {"TERRAMECH_FAILPOINT=atomic-before-rename"});
  REQUIRE(killed.status == 70);
  std::vector<fs::path> left;
  for (const auto& e : fs::directory_iterator(dir.path()))
    left.push_back(e.path());
  REQUIRE(left.size() == 1);
  const std::string name = left.front().filename().string();
  CHECK(name.rfind(".out.csv.terramech-", 0) == 0);
  const auto old = fs::file_time_type::clock::now() - std::chrono::hours(2);
  fs::last_write_time(left.front(), old);
  // Kept: a fresh one (a writer between creating and locking it), a locked one (a live writer),
  // and hidden files of other patterns.
  const auto fresh = dir.write(".other.json.terramech-Fr35h1", "fresh");
  const auto locked = dir.write(".other.json.terramech-L0cked", "live");
  fs::last_write_time(locked, old);
  const int fd = ::open(locked.c_str(), O_RDONLY);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX) == 0);
  const auto mine = dir.write(".out.csv.Ab12Cd", "mine");
  fs::last_write_time(mine, old);
  const auto r = run(kCli, {"soil", "list", "--format", "csv", "-o", out.string()});
  ::close(fd);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(!fs::exists(left.front()));
  CHECK(fs::exists(fresh));
  CHECK(fs::exists(locked));
  CHECK(fs::exists(mine));
  CHECK(slurp(out).find("\nid,name,") != std::string::npos);
}

TEST_CASE("every write, fsync, close and rename of the writers can fail: nothing is lost") {
  // Fault injection as SQLite does it: TERRAMECH_FAULT makes one named system call fail (EIO)
  // each time it is reached. Each edit and each output, failed at each point in turn, is exit 2
  // with one line, and leaves the old state (or, past the journal, a state the next edit
  // completes): never a part, never a lost soil.
  const std::vector<std::string> points = {"atomic-create", "atomic-write",   "atomic-fsync",
                                           "atomic-close",  "atomic-rename",  "stage-write",
                                           "stage-fsync",   "journal-backup", "journal-move"};
  const std::string csv = slurp(kSoils / "dry-sand-lll.yaml");
  int failed = 0;
  for (const auto& point : points) {
    INFO(point);
    const std::vector<std::string> env = {"TERRAMECH_FAULT=" + point};
    {  // soil set: one atomic write
      Site site;
      const std::string before = slurp(site.db / "dry-sand-lll.yaml");
      const auto r = run(
          kCli, {"soil", "set", "dry-sand-lll", "notes=x", "--soil-dir", site.db.string()}, env);
      if (r.status != 0) {
        ++failed;
        CHECK(r.status == 2);
        CHECK(lines(r.err) == 1);
        CHECK(slurp(site.db / "dry-sand-lll.yaml") == before);
      }
      CHECK(run(kCli, {"soil", "recover", "--soil-dir", site.db.string()}).status == 0);
      CHECK(test_support::leftovers_in(site.db).empty());
      CHECK(run(kCli, {"soil", "validate", site.db.string()}).status == 0);
    }
    {  // soil rename: staged, then the journal
      Site site;
      const auto r = run(
          kCli, {"soil", "rename", "dry-sand-lll", "moved", "--soil-dir", site.db.string()}, env);
      if (r.status != 0) {
        ++failed;
        CHECK(r.status == 2);
        CHECK(lines(r.err) == 1);
      }
      CHECK(run(kCli, {"soil", "recover", "--soil-dir", site.db.string()}).status == 0);
      const auto ids = test_support::soil_ids_in(site.db);
      CHECK((ids == std::vector<std::string>{"dry-sand-lll"} ||
             ids == std::vector<std::string>{"moved"}));
      CHECK(test_support::leftovers_in(site.db).empty());
      CHECK(run(kCli, {"soil", "validate", site.db.string()}).status == 0);
    }
    {  // an output file
      TempDir dir;
      const fs::path out = dir.path() / "out.csv";
      std::ofstream(out) << "old\n";
      const auto r = run(kCli, {"soil", "list", "--format", "csv", "-o", out.string()}, env);
      if (r.status != 0) {
        ++failed;
        CHECK(r.status == 2);
        CHECK(lines(r.err) == 1);
        CHECK(slurp(out) == "old\n");
      }
      CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 1);
    }
  }
  // Every point is reached by at least one of the three: 5 atomic points x 3 (set, the rename's
  // journal, the output) + 4 of the rename.
  CHECK(failed == 5 * 3 + 4);
}

TEST_CASE("a warning followed by an error is one line on standard error") {
  // Issue 26, "Messages": a copied vehicle file warns that its id differs, then the run fails.
  TempDir dir;
  const auto copy = dir.path() / "my-rover.yaml";
  fs::copy_file(kVehicles / "curiosity.yaml", copy);
  const auto r = run(kCli, {"report", copy.string(), "--soil", "no-such-soil"});
  CHECK(r.status == 2);
  CHECK(lines(r.err) == 1);
  CHECK(r.err.find("no-such-soil") != std::string::npos);
  // Without the error, the warning is still said.
  const auto ok = run(kCli, {"report", copy.string(), "--soil", "marssim-sand"});
  REQUIRE(ok.status == 0);
  CHECK(ok.err.find("warning") != std::string::npos);
}

TEST_CASE("soil list reads one state of the directory while another process renames") {
  // Issue 26, "Messages": `soil list` exited 2 during a concurrent rename.
  // 150 listings (fewer under AddressSanitizer, where each run is about 20 times slower).
#if defined(__SANITIZE_ADDRESS__)
  constexpr int kListings = 30;
#else
  constexpr int kListings = 150;
#endif
  Site site;
  const std::string db = site.db.string();
  fs::copy_file(kSoils / "lunar-regolith.yaml", site.db / "lunar-regolith.yaml");
  std::atomic<bool> stop{false};
  std::thread renamer([&] {
    for (int k = 0; k < 400 && !stop; ++k) {
      const bool even = k % 2 == 0;
      (void)run(kCli, {"soil", "rename", even ? "dry-sand-lll" : "moved",
                       even ? "moved" : "dry-sand-lll", "--soil-dir", db});
    }
  });
  int listed = 0;
  for (int k = 0; k < kListings; ++k) {
    const auto r = run(kCli, {"soil", "list", "--format", "csv", "--soil-dir", db});
    INFO(r.err);
    CHECK(r.status == 0);
    if (r.status != 0) break;
    CHECK(lines(r.out) == 4);  // the # line, the header and two soils, never one or three
    ++listed;
  }
  stop = true;
  renamer.join();
  CHECK(listed == kListings);
}
