#include "output_file.hpp"

namespace terramech::cli {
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
