#pragma once
// Test support: temporary files, running the CLI, and parsing the JSON it prints (with
// nlohmann/json's parser, which shares no code with its writer's number and string output).

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace test_support {

/// A fresh directory under the system temp dir, removed at scope exit.
class TempDir {
 public:
  TempDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "terramech-test-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  /// Writes `contents` to `name` in the directory and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& contents) const {
    const auto p = path_ / name;
    std::ofstream(p, std::ios::binary) << contents;
    return p;
  }

 private:
  std::filesystem::path path_;
};

struct RunResult {
  int status = -1;
  std::string out;
  std::string err;
};

#ifdef TERRAMECH_CLI
/// The executable under test: TERRAMECH_TEST_CLI when set (to run the cases against another
/// build, to see them fail before a fix), else this build's terramech.
inline std::string cli_under_test() {
  const char* other = std::getenv("TERRAMECH_TEST_CLI");
  return other != nullptr ? other : TERRAMECH_CLI;
}
#endif

/// How many times `needle` occurs in `text`, overlapping ones counted.
inline std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
    ++n;
  return n;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// In a forked child: redirects standard output and error to the files named, sets `env`
/// (NAME=VALUE), and executes `program` with `args`; never returns.
[[noreturn]] inline void exec_child(const std::string& program,
                                    const std::vector<std::string>& args, const char* out,
                                    const char* err, const std::vector<std::string>& env) {
  if (std::freopen(out, "w", stdout) == nullptr || std::freopen(err, "w", stderr) == nullptr) {
    _exit(127);
  }
  for (const auto& kv : env)
    putenv(const_cast<char*>(kv.c_str()));
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const auto& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(program.c_str(), argv.data());
  _exit(127);
}

/// The soil ids in a soil directory `dir` (its `*.yaml` files that are not hidden), sorted.
inline std::vector<std::string> soil_ids_in(const std::filesystem::path& dir) {
  std::vector<std::string> ids;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml" && e.path().filename().string().front() != '.') {
      ids.push_back(e.path().stem().string());
    }
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

/// The hidden files of a soil directory other than its lock and `.backup`: what edits left.
inline std::vector<std::string> leftovers_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.front() == '.' && n != ".terramech.lock" && n != ".backup") names.push_back(n);
  }
  return names;
}

/// Runs `program` with `args`, capturing standard output, standard error and the exit status.
inline RunResult run(const std::string& program, const std::vector<std::string>& args,
                     const std::vector<std::string>& env = {}) {
  TempDir dir;
  const auto out_path = dir.path() / "out";
  const auto err_path = dir.path() / "err";
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) exec_child(program, args, out_path.c_str(), err_path.c_str(), env);
  int wstatus = 0;
  waitpid(pid, &wstatus, 0);
  RunResult r;
  r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  return r;
}

/// Starts `program` with `args`, its output discarded; returns its pid (the caller waits).
inline pid_t spawn(const std::string& program, const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) exec_child(program, args, "/dev/null", "/dev/null", {});
  return pid;
}

/// Waits for `pid`; returns its exit status, or 128 + signal.
inline int wait_for(pid_t pid) {
  int wstatus = 0;
  waitpid(pid, &wstatus, 0);
  return WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
}

/// A parsed JSON document: nlohmann/json's `ordered_json` (objects keep the order of the text).
/// Read it with `at()` (a missing key or index throws, where `operator[]` would not),
/// `get<double>()`, `get<std::string>()`, `get<bool>()` (each throws for another type) and
/// `get_ref<const Json::array_t&>()` for the items of an array.
using Json = nlohmann::ordered_json;

/// Parses `text` as strict JSON (RFC 8259: no NaN or infinity, no trailing text, no number out of
/// the range of a double) and, beyond nlohmann/json, rejects an object with a duplicate key
/// (nlohmann would keep the last one without a word).
/// @throws nlohmann::json::parse_error for text that is not JSON, std::runtime_error for a
///   duplicate key
inline Json parse_json(const std::string& text) {
  std::vector<std::set<std::string>> keys;  // the keys seen in each open object
  const Json::parser_callback_t check = [&keys](int, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) {
      keys.emplace_back();
    } else if (event == Json::parse_event_t::object_end) {
      keys.pop_back();
    } else if (event == Json::parse_event_t::key) {
      const auto& key = parsed.get_ref<const std::string&>();
      if (!keys.back().insert(key).second) throw std::runtime_error("JSON: duplicate key " + key);
    }
    return true;
  };
  return Json::parse(text, check);
}

#ifdef TERRAMECH_SOURCE_DIR
/// `args` with the repository's vehicle and soil directories (--vehicle-dir, --soil-dir), so a
/// CLI run reads the shipped data whatever the environment says.
/// A page with a 3-D view (io/scene_view.hpp) split in two: the page without the view's section
/// (the inlined three.js holds words such as "nan" and "<script" of its own), and the view's
/// scene data (the JavaScript object after `var TERRAMECH_SCENE = `, its base64 strings of
/// heights and colours emptied: their letters may spell anything), empty when there is none.
struct PageAndScene {
  std::string page;
  std::string scene;
};
inline PageAndScene split_view3d(const std::string& html) {
  const auto start = html.find("<section id=\"terramech-view\"");
  if (start == std::string::npos) return {html, ""};
  const auto end = html.find("</section>", start);
  const std::string section = html.substr(start, end - start);
  const std::string marker = "var TERRAMECH_SCENE = ";
  const auto data = section.find(marker);
  std::string scene;
  if (data != std::string::npos) {
    const auto from = data + marker.size();
    scene = section.substr(from, section.find(";\n", from) - from);
    for (const std::string key : {"heights:\"", "rgb:\""}) {
      const auto at = scene.find(key);
      if (at == std::string::npos) continue;
      const auto open = at + key.size();
      scene.erase(open, scene.find('"', open) - open);
    }
  }
  return {html.substr(0, start) + html.substr(end + 10), scene};
}

inline std::vector<std::string> with_data(std::vector<std::string> args) {
  const std::string source = TERRAMECH_SOURCE_DIR;
  for (const std::string& a : {std::string("--vehicle-dir"), source + "/vehicles",
                               std::string("--soil-dir"), source + "/soils"})
    args.push_back(a);
  return args;
}
#endif

}  // namespace test_support
