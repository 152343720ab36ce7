#pragma once
// A directory's entries made durable: after a file in it is created, renamed or removed, an
// fsync of the directory keeps that change across a crash. Internal to the library (the atomic
// file and the soil database's journal).

#include <filesystem>

namespace terramech::detail {

/// fsync(2) of the directory `dir` (the working directory when `dir` is empty). A directory that
/// cannot be opened or synced is left as it is: some file systems refuse a directory's fsync.
void fsync_directory(const std::filesystem::path& dir);

}  // namespace terramech::detail
