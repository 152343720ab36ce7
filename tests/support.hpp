#pragma once
// Test support: temporary files, running the CLI, and a small strict JSON parser (so that the
// tests check the JSON the CLI prints without trusting the writer that produced it).

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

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

/// A parsed JSON value.
struct Json {
  using Array = std::vector<Json>;
  using Object = std::map<std::string, Json>;
  std::variant<std::nullptr_t, bool, double, std::string, std::shared_ptr<Array>,
               std::shared_ptr<Object>>
      v{nullptr};

  [[nodiscard]] bool is_null() const { return std::holds_alternative<std::nullptr_t>(v); }
  [[nodiscard]] double num() const { return std::get<double>(v); }
  [[nodiscard]] bool boolean() const { return std::get<bool>(v); }
  [[nodiscard]] const std::string& str() const { return std::get<std::string>(v); }
  [[nodiscard]] const Array& arr() const { return *std::get<std::shared_ptr<Array>>(v); }
  [[nodiscard]] const Object& obj() const { return *std::get<std::shared_ptr<Object>>(v); }
  [[nodiscard]] bool has(const std::string& k) const { return obj().count(k) != 0; }
  const Json& operator[](const std::string& k) const {
    const auto it = obj().find(k);
    if (it == obj().end()) throw std::runtime_error("JSON has no key " + k);
    return it->second;
  }
  const Json& operator[](std::size_t i) const { return arr().at(i); }
};

class JsonParser {
 public:
  explicit JsonParser(const std::string& s) : s_(s) {}
  Json parse() {
    Json j = value();
    ws();
    if (i_ != s_.size()) fail("trailing characters");
    return j;
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error("invalid JSON at offset " + std::to_string(i_) + ": " + what);
  }
  void ws() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_])))
      ++i_;
  }
  bool take(const char* lit) {
    const std::string l(lit);
    if (s_.compare(i_, l.size(), l) == 0) {
      i_ += l.size();
      return true;
    }
    return false;
  }
  std::string string() {
    if (s_[i_] != '"') fail("expected string");
    ++i_;
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (static_cast<unsigned char>(s_[i_]) < 0x20) fail("control character in string");
      if (s_[i_] == '\\') {
        ++i_;
        if (i_ >= s_.size()) fail("bad escape");
        const char c = s_[i_];
        if (c == 'u') {
          out += '?';
          i_ += 4;
        } else if (c == 'n') {
          out += '\n';
        } else if (c == 't') {
          out += '\t';
        } else if (c == 'r') {
          out += '\r';
        } else if (c == '"' || c == '\\' || c == '/') {
          out += c;
        } else {
          fail("bad escape");
        }
        ++i_;
      } else {
        out += s_[i_++];
      }
    }
    if (i_ >= s_.size()) fail("unterminated string");
    ++i_;
    return out;
  }
  Json value() {
    ws();
    if (i_ >= s_.size()) fail("unexpected end");
    Json j;
    const char c = s_[i_];
    if (c == '{') {
      ++i_;
      auto o = std::make_shared<Json::Object>();
      ws();
      if (s_[i_] == '}') {
        ++i_;
      } else {
        for (;;) {
          ws();
          std::string k = string();
          ws();
          if (s_[i_++] != ':') fail("expected :");
          if (o->count(k) != 0) fail("duplicate key " + k);
          (*o)[k] = value();
          ws();
          if (s_[i_] == ',') {
            ++i_;
            continue;
          }
          if (s_[i_] == '}') {
            ++i_;
            break;
          }
          fail("expected , or }");
        }
      }
      j.v = o;
    } else if (c == '[') {
      ++i_;
      auto a = std::make_shared<Json::Array>();
      ws();
      if (s_[i_] == ']') {
        ++i_;
      } else {
        for (;;) {
          a->push_back(value());
          ws();
          if (s_[i_] == ',') {
            ++i_;
            continue;
          }
          if (s_[i_] == ']') {
            ++i_;
            break;
          }
          fail("expected , or ]");
        }
      }
      j.v = a;
    } else if (c == '"') {
      j.v = string();
    } else if (take("true")) {
      j.v = true;
    } else if (take("false")) {
      j.v = false;
    } else if (take("null")) {
      j.v = nullptr;
    } else {
      const char* begin = s_.c_str() + i_;
      char* end = nullptr;
      const double d = std::strtod(begin, &end);
      if (end == begin) fail("expected a value");
      const std::string token(begin, static_cast<std::size_t>(end - begin));
      if (token.find_first_of("nNiI") != std::string::npos) fail("non-finite number");
      i_ += static_cast<std::size_t>(end - begin);
      j.v = d;
    }
    return j;
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

inline Json parse_json(const std::string& s) {
  return JsonParser(s).parse();
}

}  // namespace test_support
