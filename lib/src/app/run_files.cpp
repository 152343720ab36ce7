#include "terramech/app/run_files.hpp"

#include <mutex>
#include <vector>

#include "terramech/app/face.hpp"
#include "terramech/error.hpp"
#include "terramech/io/atomic_file.hpp"
#include "terramech/io/message.hpp"

namespace terramech::app {
namespace {

// The inputs of the run (a CLI process is one run). Only the CLI writes outputs a run could
// clobber; the Python package never writes one, and keeps no list that would grow with every
// call.
std::mutex g_mutex;
std::vector<std::filesystem::path> g_inputs;

}  // namespace

void note_input(const std::filesystem::path& path) {
  if (face() != Face::cli) return;
  const std::lock_guard lock(g_mutex);
  g_inputs.push_back(path);
}

void check_not_input(const std::string& option, const std::filesystem::path& path) {
  const std::lock_guard lock(g_mutex);
  for (const auto& input : g_inputs) {
    if (same_file(input, path)) {
      throw InputError(spelled(option) + ": \"" + one_line(path.string()) +
                       "\" is an input of this run (" + one_line(input.string()) +
                       "); write the output to another file");
    }
  }
}

}  // namespace terramech::app
