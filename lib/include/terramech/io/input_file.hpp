#pragma once
/// @file input_file.hpp
/// The one way terramech reads an input file: only a regular file (or a symbolic link to one)
/// is read, at most kMaxInputBytes of it, and its text must be UTF-8 without NUL bytes. A
/// device, FIFO, directory or symlink loop is refused at once instead of hanging or reading
/// without end.

#include <cstddef>
#include <filesystem>
#include <string>

namespace terramech {

/// The largest input file read [bytes]: 16 MiB.
inline constexpr std::size_t kMaxInputBytes = std::size_t{16} << 20;

/// The text of the file at `path`.
/// @throws InputError naming the file when it is missing, not a regular file, larger than
///   kMaxInputBytes, unreadable, UTF-16, or not valid UTF-8 (with the line of the first bad byte)
[[nodiscard]] std::string read_input_file(const std::filesystem::path& path);

/// Checks that `text`, read from `origin`, is UTF-8 without NUL bytes (UTF-16 is refused).
/// @throws InputError naming `origin` and the line of the first bad byte
void check_text(const std::string& text, const std::string& origin);

/// True when `path` is a regular file or a symbolic link to one; false for anything else,
/// including a dangling link or a symlink loop (never throws).
[[nodiscard]] bool is_regular_file_no_throw(const std::filesystem::path& path);

}  // namespace terramech
