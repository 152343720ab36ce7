#include "output_file.hpp"

#include <vector>

#include "terramech/error.hpp"
#include "terramech/io/message.hpp"

namespace terramech::cli {
namespace {

std::vector<std::filesystem::path>& inputs() {
  static std::vector<std::filesystem::path> files;
  return files;
}

}  // namespace

void note_input(const std::filesystem::path& path) {
  inputs().push_back(path);
}

void check_not_input(const std::string& option, const std::filesystem::path& path) {
  for (const auto& input : inputs()) {
    if (same_file(input, path)) {
      throw InputError(option + ": \"" + one_line(path.string()) + "\" is an input of this run (" +
                       one_line(input.string()) + "); write the output to another file");
    }
  }
}

void write_output_file(const std::string& option, const std::filesystem::path& path,
                       std::string_view text) {
  check_not_input(option, path);
  write_file_atomically(path, text, option);
}

std::unique_ptr<AtomicFile> open_output_file(const std::string& option,
                                             const std::filesystem::path& path) {
  check_not_input(option, path);
  return std::make_unique<AtomicFile>(path, option);
}

}  // namespace terramech::cli
