#pragma once
// The files a run reads and writes: every input file is noted, and an output (`-o`,
// `--sweep-output`) that is one of them is refused, so that no run clobbers its own input.
// Outputs are written atomically (terramech/io/atomic_file.hpp).

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "terramech/app/run_files.hpp"
#include "terramech/io/atomic_file.hpp"

namespace terramech::cli {

using app::check_not_input;
using app::note_input;

/// Writes `text` to `path` atomically, after check_not_input.
void write_output_file(const std::string& option, const std::filesystem::path& path,
                       std::string_view text);

/// An AtomicFile for `path`, after check_not_input.
[[nodiscard]] std::unique_ptr<AtomicFile> open_output_file(const std::string& option,
                                                           const std::filesystem::path& path);

}  // namespace terramech::cli
