#include "buffered_stdout.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace terramech::cli {

BufferedStdout::BufferedStdout() {
  std::cout.flush();
  std::fflush(stdout);
  memory_ = ::memfd_create("terramech-stdout", MFD_CLOEXEC);
  if (memory_ < 0) return;  // no memory file: standard output is written as it goes
  real_ = ::dup(STDOUT_FILENO);
  if (real_ < 0 || ::dup2(memory_, STDOUT_FILENO) < 0) {
    if (real_ >= 0) ::close(real_);
    ::close(memory_);
    real_ = memory_ = -1;
  }
}

BufferedStdout::~BufferedStdout() {
  discard();
}

void BufferedStdout::restore() {
  std::cout.flush();
  std::fflush(stdout);
  if (real_ >= 0) {
    ::dup2(real_, STDOUT_FILENO);
    ::close(real_);
    real_ = -1;
  }
}

void BufferedStdout::discard() {
  restore();
  if (memory_ >= 0) ::close(memory_);
  memory_ = -1;
}

std::string BufferedStdout::release() {
  std::cout.flush();
  const bool stream_failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  const int stream_errno = errno;
  restore();
  std::string error = stream_failed ? std::strerror(stream_errno) : "";
  if (memory_ >= 0) {
    if (error.empty() && ::lseek(memory_, 0, SEEK_SET) == 0) {
      char buf[65536];
      for (;;) {
        const ssize_t n = ::read(memory_, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        for (ssize_t done = 0; done < n && error.empty();) {
          const ssize_t w = ::write(STDOUT_FILENO, buf + done, static_cast<std::size_t>(n - done));
          if (w < 0 && errno == EINTR) continue;
          if (w < 0)
            error = std::strerror(errno);
          else
            done += w;
        }
        if (!error.empty()) break;
      }
    }
    ::close(memory_);
    memory_ = -1;
  }
  if (error.empty() && ::fsync(STDOUT_FILENO) != 0 && errno != EINVAL && errno != EROFS &&
      errno != EBADF) {
    error = std::strerror(errno);  // a regular file on a full disk fails here at the latest
  }
  return error;
}

}  // namespace terramech::cli
