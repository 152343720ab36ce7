#pragma once
/// @file run_files.hpp
/// The files a run reads: every input file is noted, so that an output (`-o`, `--passes-out`,
/// `--sweep-output`) that is one of them can be refused and no run clobbers its own input.

#include <filesystem>
#include <string>

namespace terramech::app {

/// Records that the run reads `path`.
void note_input(const std::filesystem::path& path);

/// Throws an InputError naming `option` (as the face spells it) when `path` is one of the files
/// the run reads.
void check_not_input(const std::string& option, const std::filesystem::path& path);

}  // namespace terramech::app
