#pragma once
// The advisory lock of a soil database: an exclusive flock on `DIR/.terramech.lock`, which
// holds the holder's pid. Internal to the library.

#include <filesystem>

namespace terramech::detail {

/// Holds the database lock for its lifetime.
class DirectoryLock {
 public:
  /// Waits up to `wait_seconds` [s] for the lock.
  /// @throws InputError when the lock file cannot be made (it is a symbolic link, or the
  ///   directory is read-only), or when another process holds the lock longer (naming its pid)
  DirectoryLock(const std::filesystem::path& dir, double wait_seconds);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace terramech::detail
