#include "soil/directory_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>
#include <thread>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/message.hpp"

namespace terramech::detail {
namespace {

// The pid the holder wrote into the lock file, or "unknown".
std::string holder_of(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string pid(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' '))
    pid.pop_back();
  const bool digits = !pid.empty() && pid.find_first_not_of("0123456789") == std::string::npos;
  return digits ? pid : "unknown";
}

}  // namespace

DirectoryLock::DirectoryLock(const std::filesystem::path& dir, double wait_seconds) {
  const std::filesystem::path path = dir / ".terramech.lock";
  const std::string shown = one_line(path.string());
  // O_NOFOLLOW: a lock file that is a symbolic link (even a dangling one) is never followed,
  // so locking cannot create or change a file outside the directory.
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC | O_NOCTTY, 0644);
  if (fd_ < 0) {
    const int e = errno;
    if (e == ELOOP) {
      throw InputError(shown + ": the lock file is a symbolic link; remove it (the database " +
                       "never follows one)");
    }
    throw InputError(shown + ": cannot create the lock file: " + std::strerror(e));
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw InputError(shown + ": the lock file is not a regular file; remove it");
  }
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) break;
    if (errno != EWOULDBLOCK && errno != EINTR) {
      const int e = errno;
      ::close(fd_);
      throw InputError(shown + ": cannot lock the soil database: " + std::strerror(e));
    }
    const std::chrono::duration<double> waited = std::chrono::steady_clock::now() - start;
    if (waited.count() >= wait_seconds) {
      const std::string pid = holder_of(fd_);
      ::close(fd_);
      throw InputError("soil database " + one_line(dir.string()) + " is locked by process " + pid +
                       " (waited " + format_number(wait_seconds, 3) +
                       " s); try again, or wait longer (SoilDatabase lock_wait_seconds)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) {
    (void)!::pwrite(fd_, pid.data(), pid.size(), 0);  // the pid is for messages only
  }
}

DirectoryLock::~DirectoryLock() {
  ::flock(fd_, LOCK_UN);
  ::close(fd_);
}

}  // namespace terramech::detail
