#pragma once
/// @file input_file.hpp
/// The one way terramech reads an input file: only a regular file (or a symbolic link to one)
/// is read, at most kMaxInputBytes of it, and its text must be UTF-8 without NUL bytes. A
/// device, FIFO, directory or symlink loop is refused at once instead of hanging or reading
/// without end.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace terramech {

/// The largest input file read [bytes]: 16 MiB.
inline constexpr std::size_t kMaxInputBytes = std::size_t{16} << 20;

/// The text of the file at `path`.
/// @throws InputError naming the file when it is missing, not a regular file, larger than
///   kMaxInputBytes, unreadable, UTF-16, or not valid UTF-8 (with the line of the first bad byte)
[[nodiscard]] std::string read_input_file(const std::filesystem::path& path);

/// Checks that `path` is a regular file (or a link to one) that can be opened for reading.
/// @throws InputError as read_input_file
void check_input_file(const std::filesystem::path& path);

/// The bytes of the regular file at `path`, at most `max_bytes` of them (binary inputs: PGM
/// rasters); `limit` says in the error what the limit is ("the 64 MiB a raster may have").
/// @throws InputError as read_input_file, or when the file is larger
[[nodiscard]] std::string read_binary_input_file(const std::filesystem::path& path,
                                                 std::size_t max_bytes, const std::string& limit);

/// Checks that `text`, read from `origin`, is UTF-8 without NUL bytes (UTF-16 is refused).
/// @throws InputError naming `origin` and the line of the first bad byte
void check_text(const std::string& text, const std::string& origin);

/// True when `path` is a regular file or a symbolic link to one; false for anything else,
/// including a dangling link or a symlink loop (never throws).
[[nodiscard]] bool is_regular_file_no_throw(const std::filesystem::path& path);

/// The stems of the `*.yaml` regular files (or links to one) in `dir` that are not hidden,
/// sorted: the ids of a soil or vehicle directory. Empty when `dir` cannot be read.
[[nodiscard]] std::vector<std::string> yaml_ids_in(const std::filesystem::path& dir);

/// The extension of `path` in lower case (`out.JSON` gives `.json`): every extension terramech
/// reads a format from is case-insensitive.
[[nodiscard]] std::string lower_extension(const std::filesystem::path& path);

}  // namespace terramech
