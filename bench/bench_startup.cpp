// Start-up benchmark (issue 16): the wall time of `terramech --help` against an empty C++
// program built with the same flags (empty_cxx_program.cpp: it loads the C++ runtime, as the
// issue's "empty C++ program" of about 3 ms did) and against `int main() {}` (libc only, for
// what the runtime itself costs), each run many times, interleaved so that all see the same
// machine load, and the medians compared. The target is a ratio of 2 at most to the empty C++
// program. Report only: the guard that keeps the start-up small without timing is
// tests/test_cli_startup.cpp (the shared libraries loaded).
//
// Then `terrain stats` of a 4 x 4 ESRI ASCII grid, whole process (issue "Speed": at most
// 15 ms), in the plain form the library reads itself and, for comparison, with its rows wrapped
// (a form only GDAL reads, so the process loads GDAL).
//
//   terramech_startup_bench [--runs N]     (default 200 runs of each)

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

// The wall time of one run of `argv` [s], its output to /dev/null; negative when it fails.
double run_once(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int error = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) return -1.0;
  int status = 0;
  waitpid(pid, &status, 0);
  const auto stop = std::chrono::steady_clock::now();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1.0;
  return std::chrono::duration<double>(stop - start).count();
}

// The median of `v` (sorted in place).
double median(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  long runs = 200;
  if (argc == 3 && std::string(argv[1]) == "--runs") runs = std::strtol(argv[2], nullptr, 10);
  if (runs < 1 || runs > 100000 || (argc != 1 && argc != 3)) {
    std::fprintf(stderr, "usage: %s [--runs N]   (N from 1 to 100000)\n", argv[0]);
    return 2;
  }
  const std::vector<std::string> empty{TERRAMECH_EMPTY_PROGRAM};
  const std::vector<std::string> empty_cxx{TERRAMECH_EMPTY_CXX_PROGRAM};
  const std::vector<std::string> help{TERRAMECH_CLI, "--help"};
  std::vector<double> t_empty;
  std::vector<double> t_cxx;
  std::vector<double> t_help;
  for (int k = 0; k < 5; ++k) {  // warm the page cache
    run_once(empty);
    run_once(empty_cxx);
    run_once(help);
  }
  for (long k = 0; k < runs; ++k) {
    const double a = run_once(empty);
    const double c = run_once(empty_cxx);
    const double b = run_once(help);
    if (a < 0.0 || b < 0.0 || c < 0.0) {
      std::fprintf(stderr, "%s failed\n",
                   a < 0.0   ? TERRAMECH_EMPTY_PROGRAM
                   : c < 0.0 ? TERRAMECH_EMPTY_CXX_PROGRAM
                             : TERRAMECH_CLI);
      return 1;
    }
    t_empty.push_back(a);
    t_cxx.push_back(c);
    t_help.push_back(b);
  }
  // The grids, in a directory of their own.
  char dir_template[] = "/tmp/terramech-startup-XXXXXX";
  const char* dir = mkdtemp(dir_template);
  if (dir == nullptr) {
    std::perror("mkdtemp");
    return 1;
  }
  const std::string head = "ncols 4\nnrows 4\nxllcorner 0\nyllcorner 0\ncellsize 1\n";
  const std::string plain = std::string(dir) + "/plain.asc";
  const std::string wrapped = std::string(dir) + "/wrapped.asc";
  std::ofstream(plain) << head << "1 2 3 4\n2 3 4 5\n3 4 5 6\n4 5 6 7\n";
  std::ofstream(wrapped) << head << "1 2 3 4 2 3 4 5\n3 4 5 6 4 5 6 7\n";
  const std::vector<std::string> stats_plain{TERRAMECH_CLI, "terrain", "stats", plain};
  const std::vector<std::string> stats_gdal{TERRAMECH_CLI, "terrain", "stats", wrapped};
  std::vector<double> t_plain;
  std::vector<double> t_gdal;
  const long stats_runs = std::max(1L, runs / 4);
  for (long k = -2; k < stats_runs; ++k) {  // the first two warm the page cache
    const double a = run_once(stats_plain);
    const double b = run_once(stats_gdal);
    if (a < 0.0 || b < 0.0) {
      std::fprintf(stderr, "terramech terrain stats failed\n");
      return 1;
    }
    if (k < 0) continue;
    t_plain.push_back(a);
    t_gdal.push_back(b);
  }
  std::remove(plain.c_str());
  std::remove(wrapped.c_str());
  rmdir(dir);

  const double m_empty = median(t_empty);
  const double m_cxx = median(t_cxx);
  const double m_help = median(t_help);
  std::printf("start-up, median of %ld interleaved runs each (wall time, spawn to exit)\n", runs);
  std::printf("  empty program (int main() {}, libc only)   %8.3f ms   (min %.3f ms)\n",
              1e3 * m_empty, 1e3 * t_empty.front());
  std::printf("  empty C++ program with libstdc++ loaded    %8.3f ms   (min %.3f ms)\n",
              1e3 * m_cxx, 1e3 * t_cxx.front());
  std::printf("  terramech --help                           %8.3f ms   (min %.3f ms)\n",
              1e3 * m_help, 1e3 * t_help.front());
  std::printf("  ratio to the empty program                 %8.2f\n", m_help / m_empty);
  std::printf("  ratio to the empty C++ program             %8.2f      (target: at most 2)\n",
              m_help / m_cxx);
  std::printf("terrain stats of a 4 x 4 ESRI ASCII grid, median of %ld interleaved runs each\n",
              stats_runs);
  std::printf("  plain form (read without GDAL)             %8.3f ms   (target: at most 15 ms)\n",
              1e3 * median(t_plain));
  std::printf("  rows wrapped (read through GDAL)           %8.3f ms\n", 1e3 * median(t_gdal));
  return 0;
}
