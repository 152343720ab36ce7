#pragma once
// Standard output is collected while a command runs and copied out only when it succeeds, so
// that a failing command prints nothing but its one line on standard error, and a failed write
// to standard output (a full disk, a closed pipe) is an error like any other.

#include <string>

namespace terramech::cli {

class BufferedStdout {
 public:
  /// Redirects file descriptor 1 (std::cout, printf) into a memory file.
  BufferedStdout();
  /// Discards what was collected unless released.
  ~BufferedStdout();
  BufferedStdout(const BufferedStdout&) = delete;
  BufferedStdout& operator=(const BufferedStdout&) = delete;

  /// Restores standard output and copies what was collected to it; empty on success, else
  /// the reason the write failed.
  [[nodiscard]] std::string release();
  /// Restores standard output and drops what was collected.
  void discard();

 private:
  void restore();
  int real_ = -1;
  int memory_ = -1;
};

}  // namespace terramech::cli
