#include "terramech/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <streambuf>

#include "io/directory_sync.hpp"
#include "io/failpoint.hpp"
#include "terramech/error.hpp"
#include "terramech/io/message.hpp"

namespace terramech {
namespace fs = std::filesystem;
// Not in the anonymous namespace: AtomicFile::Impl, a class with linkage, holds one.
namespace detail {

// A stream buffer over a file descriptor that remembers the first write error.
class FdBuffer : public std::streambuf {
 public:
  explicit FdBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }
  FdBuffer(const FdBuffer&) = delete;
  FdBuffer& operator=(const FdBuffer&) = delete;
  ~FdBuffer() override = default;
  /// errno of the first failed write, or 0.
  [[nodiscard]] int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const char* p = pbase();
    while (p < pptr() && error_ == 0) {
      const ssize_t n = detail::fault("atomic-write")
                            ? -1
                            : ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
      } else {
        p += n;
      }
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return error_ == 0;
  }
  int fd_;
  int error_ = 0;
  char buffer_[65536];
};

void fsync_directory(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace detail
namespace {

bool starts_with(const std::string& s, const char* head) {
  return s.rfind(head, 0) == 0;
}

std::string normal_absolute(const fs::path& path) {
  std::error_code ec;
  return fs::absolute(path, ec).lexically_normal().string();
}

bool under_special_tree(const std::string& s) {
  return starts_with(s, "/dev/") || starts_with(s, "/proc/");
}

// A path that names a file descriptor the caller opened (`/dev/stdout`, `/dev/fd/3`,
// `/proc/self/fd/1`): written into, never replaced, whatever the descriptor is.
bool names_descriptor(const std::string& s) {
  if (s == "/dev/stdout" || s == "/dev/stderr" || starts_with(s, "/dev/fd/")) return true;
  if (!starts_with(s, "/proc/")) return false;
  const auto fd = s.find("/fd/");
  return fd != std::string::npos && s.find('/', fd + 4) == std::string::npos &&
         s.find('/', 6) == fd;
}

// Temporary files are `.NAME.terramech-XXXXXX`, locked (flock) while their writer lives.
constexpr std::string_view kTemporaryMark = ".terramech-";

bool temporary_name(const std::string& name) {
  const std::size_t at = name.rfind(kTemporaryMark);
  return name.size() > 1 && name.front() == '.' && at != std::string::npos && at > 1 &&
         name.size() == at + kTemporaryMark.size() + 6;
}

// Removes the temporary files that killed writers left in `dir`: of this pattern, regular,
// ours, not locked by a live writer, and unchanged for a minute (so that a file between its
// creation and its lock is never taken). Errors are ignored: this is housekeeping.
void remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  const auto now = fs::file_time_type::clock::now();
  for (fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!temporary_name(name)) continue;
    const int fd = ::open(it->path().c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) continue;
    struct stat st {};
    std::error_code time_ec;
    const auto changed = fs::last_write_time(it->path(), time_ec);
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_uid == ::geteuid() && !time_ec &&
        now - changed > std::chrono::minutes(1) && ::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      ::unlink(it->path().c_str());
    }
    ::close(fd);
  }
}

mode_t new_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

struct AtomicFile::Impl {
  std::string option;
  std::string shown;   // the path as given, for messages
  fs::path target;     // the file replaced (a link's target), or the device written into
  fs::path temporary;  // empty when writing into a device
  int fd = -1;
  std::unique_ptr<detail::FdBuffer> buffer;
  std::unique_ptr<std::ostream> out;
  bool committed = false;

  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(option + ": cannot write \"" + shown + "\": " + why);
  }
  void discard() {
    if (fd >= 0) ::close(fd);
    fd = -1;
    if (!temporary.empty()) ::unlink(temporary.c_str());
  }
};

AtomicFile::AtomicFile(const fs::path& path, std::string option) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.option = std::move(option);
  m.shown = one_line(path.string());
  m.target = path;
  struct stat link {};
  struct stat st {};
  bool exists = false;
  bool direct = false;
  const std::string normal = normal_absolute(path);
  if (::lstat(path.c_str(), &link) == 0) {
    if (::stat(path.c_str(), &st) != 0) {
      m.fail(errno == ELOOP ? "a loop of symbolic links" : "a symbolic link to nothing");
    }
    exists = true;
    if (S_ISDIR(st.st_mode)) m.fail("it is a directory");
    direct = !S_ISREG(st.st_mode) || names_descriptor(normal);
    if (!direct && (S_ISLNK(link.st_mode) || under_special_tree(normal))) {
      // A link, or a regular file reached through /proc or /dev (`/proc/self/cwd/out.json`):
      // the real file, replaced like any other.
      char resolved[PATH_MAX];
      if (::realpath(path.c_str(), resolved) == nullptr) m.fail(std::strerror(errno));
      m.target = resolved;
    }
  } else if (errno != ENOENT) {
    m.fail(std::strerror(errno));
  } else if (under_special_tree(normal) && !names_descriptor(normal)) {
    char resolved[PATH_MAX];
    if (::realpath(path.parent_path().c_str(), resolved) == nullptr) {
      m.fail("no directory \"" + one_line(path.parent_path().string()) + "\"");
    }
    m.target = fs::path(resolved) / path.filename();
  }
  if (!direct && starts_with(normal_absolute(m.target), "/proc/")) {
    m.fail("a file of /proc is not an output");
  }
  if (direct) {
    // O_NONBLOCK: a FIFO without a reader is an error, not a hang.
    m.fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (m.fd < 0) m.fail(errno == ENXIO ? "a FIFO with no reader" : std::strerror(errno));
    const int flags = ::fcntl(m.fd, F_GETFL);
    if (flags >= 0) ::fcntl(m.fd, F_SETFL, flags & ~O_NONBLOCK);
  } else {
    if (exists && ((st.st_mode & 0222) == 0 || ::access(m.target.c_str(), W_OK) != 0)) {
      m.fail("the file is read-only");
    }
    const fs::path dir = m.target.parent_path();
    remove_stale_temporaries(dir);
    std::string name = ".";
    name.append(m.target.filename().string()).append(kTemporaryMark).append("XXXXXX");
    std::string pattern = (dir / name).string();
    m.fd = detail::fault("atomic-create") ? -1 : ::mkstemp(pattern.data());
    if (m.fd < 0) {
      m.fail(errno == ENOENT ? "no directory \"" + one_line(dir.string()) + "\""
                             : std::strerror(errno));
    }
    m.temporary = pattern;
    (void)::flock(m.fd, LOCK_EX | LOCK_NB);  // ours while we live: not stale
    const mode_t mode = exists ? (st.st_mode & 07777) : new_file_mode();
    if (::fchmod(m.fd, mode) != 0) {
      const int e = errno;
      m.discard();
      m.fail(std::strerror(e));
    }
  }
  m.buffer = std::make_unique<detail::FdBuffer>(m.fd);
  m.out = std::make_unique<std::ostream>(m.buffer.get());
}

AtomicFile::~AtomicFile() {
  if (!impl_->committed) impl_->discard();
}

std::ostream& AtomicFile::stream() {
  return *impl_->out;
}

void AtomicFile::commit() {
  Impl& m = *impl_;
  m.out->flush();
  int error = m.buffer->error();
  if (error == 0 && !*m.out) error = EIO;
  if (error == 0 && m.temporary.empty()) {
    // A device: fsync fails with EINVAL on most of them, which is not an error.
    if (::fsync(m.fd) != 0 && errno != EINVAL && errno != EROFS) error = errno;
  } else if (error == 0 && (detail::fault("atomic-fsync") || ::fsync(m.fd) != 0)) {
    error = errno;
  }
  const int fd = m.fd;
  m.fd = -1;
  if ((::close(fd) != 0 || detail::fault("atomic-close")) && error == 0) error = errno;
  if (error != 0) {
    m.discard();
    m.fail(std::strerror(error));
  }
  if (!m.temporary.empty()) {
    detail::failpoint("atomic-before-rename");
    if (detail::fault("atomic-rename") || ::rename(m.temporary.c_str(), m.target.c_str()) != 0) {
      error = errno;
      m.discard();
      m.fail(std::strerror(error));
    }
    detail::fsync_directory(m.target.parent_path());
  }
  m.committed = true;
}

void write_file_atomically(const fs::path& path, std::string_view text, const std::string& option) {
  AtomicFile file(path, option);
  file.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  file.commit();
}

bool same_file(const fs::path& a, const fs::path& b) {
  struct stat sa {};
  struct stat sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

}  // namespace terramech
