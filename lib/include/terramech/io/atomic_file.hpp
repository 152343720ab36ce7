#pragma once
/// @file atomic_file.hpp
/// The one way terramech writes an output file (`-o`, `--sweep-output`, the soil database).
///
/// - A regular file is replaced atomically: the text goes to a unique temporary file beside it
///   (mkstemp), every write is checked, the file is fsync'ed and closed, then renamed over the
///   target. The target keeps its permissions; a new file gets 0666 minus the umask.
/// - A read-only target is refused; a directory is refused.
/// - A symbolic link stays a link: the file it points to is replaced, atomically.
/// - A device or FIFO (`/dev/stdout`, `/dev/null`), and any path under /dev or /proc, is
///   written into directly.
/// - A failed write leaves nothing behind, and no other file (`FILE.tmp`) is touched.

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>

namespace terramech {

/// An output file being written; nothing is visible at the path until commit().
class AtomicFile {
 public:
  /// Opens the temporary file (or the device) for `path`; `option` names the path in errors
  /// ("-o").
  /// @throws InputError when the path cannot be written (read-only, a directory, no such
  ///   directory, a dangling link)
  AtomicFile(const std::filesystem::path& path, std::string option);
  /// Removes the temporary file unless committed.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The stream to write to.
  [[nodiscard]] std::ostream& stream();
  /// Flushes, syncs and closes the file, then renames it over the target.
  /// @throws InputError naming the option, the path and the system's reason
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes `text` to `path` through an AtomicFile.
/// @throws InputError as AtomicFile
void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           const std::string& option);

/// True when `a` and `b` both exist and are the same file (device and inode); never throws.
[[nodiscard]] bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace terramech
