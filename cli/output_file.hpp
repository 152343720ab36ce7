#pragma once
// The files a run reads and writes: every input file is noted, and an output (`-o`,
// `--sweep-output`) that is one of them is refused, so that no run clobbers its own input.
// Outputs are written atomically (terramech/io/atomic_file.hpp).

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "terramech/io/atomic_file.hpp"

namespace terramech::cli {

/// Records that the run reads `path`.
void note_input(const std::filesystem::path& path);

/// Throws an InputError naming `option` when `path` is one of the files the run reads.
void check_not_input(const std::string& option, const std::filesystem::path& path);

/// Writes `text` to `path` atomically, after check_not_input.
void write_output_file(const std::string& option, const std::filesystem::path& path,
                       std::string_view text);

/// An AtomicFile for `path`, after check_not_input.
[[nodiscard]] std::unique_ptr<AtomicFile> open_output_file(const std::string& option,
                                                           const std::filesystem::path& path);

}  // namespace terramech::cli
