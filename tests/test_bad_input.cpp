// The bad-input corpus (tests/bad-input/cases.txt): every reproducer through the real
// executable gives exit status 2, one line on standard error and nothing on standard output.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include "support.hpp"

namespace fs = std::filesystem;
using test_support::TempDir;

namespace {

const std::string kCli = test_support::cli_under_test();
const fs::path kSource = TERRAMECH_SOURCE_DIR;
const fs::path kCorpus = kSource / "tests" / "bad-input";

// `\n`, `\e` and `\xNN` in an argument.
std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\' || i + 1 >= s.size()) {
      out += s[i];
    } else if (s[i + 1] == 'n') {
      out += '\n';
      ++i;
    } else if (s[i + 1] == 'e') {
      out += '\x1b';
      ++i;
    } else if (s[i + 1] == 'x' && i + 3 < s.size()) {
      out += static_cast<char>(std::stoi(s.substr(i + 2, 2), nullptr, 16));
      i += 3;
    } else {
      out += s[i];
    }
  }
  return out;
}

// The placeholders of one case; every directory it makes is removed with it.
class Case {
 public:
  std::string expand(const std::string& word) {
    std::string w = word;
    replace(w, "{in}", kCorpus.string());
    replace(w, "{soils}", (kSource / "soils").string());
    replace(w, "{vehicles}", (kSource / "vehicles").string());
    replace(w, "{studies}", (kSource / "examples" / "studies").string());
    for (const char* special : {"zero", "fifo", "loop", "big"}) {
      const std::string name = special;
      if (w.find("{tmp+" + name + "}") != std::string::npos) {
        make(name);
        replace(w, "{tmp+" + name + "}", tmp_.path().string());
      }
      if (w.find("{" + name + "}") != std::string::npos) {
        replace(w, "{" + name + "}", make(name).string());
      }
    }
    replace(w, "{tmp}", tmp_.path().string());
    if (w.rfind("{db:", 0) == 0) {
      const std::string file = w.substr(4, w.size() - 5);
      dbs_.push_back(std::make_unique<TempDir>());
      fs::copy_file(kCorpus / file, dbs_.back()->path() / file);
      w = dbs_.back()->path().string();
    }
    return unescape(w);
  }

 private:
  static void replace(std::string& s, const std::string& from, const std::string& to) {
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
  }
  fs::path make(const std::string& what) {
    const fs::path p = tmp_.path() / (what + ".yaml");
    if (fs::exists(fs::symlink_status(p))) return p;
    if (what == "zero") fs::create_symlink("/dev/zero", p);
    if (what == "loop") fs::create_symlink(p, p);
    if (what == "fifo") ::mkfifo(p.c_str(), 0644);
    if (what == "big") {
      std::ofstream out(p, std::ios::binary);
      const std::string line(1023, '#');
      for (int k = 0; k < 17 * 1024; ++k)
        out << line << '\n';
    }
    return p;
  }
  TempDir tmp_;
  std::vector<std::unique_ptr<TempDir>> dbs_;
};

}  // namespace

TEST_CASE("every reproducer of tests/bad-input gives exit 2, one line and no output") {
  std::ifstream cases(kCorpus / "cases.txt");
  REQUIRE(cases);
  std::string line;
  int count = 0;
  while (std::getline(cases, line)) {
    if (line.empty() || line.front() == '#') continue;
    const auto sep = line.find(" ;; ");
    REQUIRE(sep != std::string::npos);
    std::string expected = line.substr(0, sep);
    const bool negated = expected.front() == '!';
    if (negated) expected.erase(0, 1);
    Case c;
    std::vector<std::string> args;
    std::istringstream words(line.substr(sep + 4));
    for (std::string w; words >> w;)
      args.push_back(c.expand(w));
    ++count;
    INFO("case: " << line);
    const auto r = test_support::run(kCli, args);
    INFO("stderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    if (negated) {
      CHECK_THAT(r.err, !Catch::Matchers::Contains(expected));
    } else {
      CHECK_THAT(r.err, Catch::Matchers::Contains(expected));
    }
  }
  CHECK(count > 40);
}
