#include "terramech/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>

#include "terramech/error.hpp"
#include "terramech/io/message.hpp"

namespace terramech {
namespace {

// Closes a file descriptor at scope exit.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

int line_at(const std::string& text, std::size_t offset) {
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

}  // namespace

bool is_regular_file_no_throw(const std::filesystem::path& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

void check_text(const std::string& text, const std::string& origin) {
  const std::string where = one_line(origin);
  if (text.size() >= 2 &&
      ((text[0] == '\xff' && text[1] == '\xfe') || (text[0] == '\xfe' && text[1] == '\xff'))) {
    throw InputError(where + ":1: the file is UTF-16; save it as UTF-8");
  }
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    throw InputError(where + ":" + std::to_string(line_at(text, nul)) +
                     ": not a text file (it contains a NUL byte, binary data or UTF-16)");
  }
  if (const auto bad = invalid_utf8_at(text); bad != std::string::npos) {
    throw InputError(where + ":" + std::to_string(line_at(text, bad)) + ": not valid UTF-8 (byte " +
                     std::to_string(bad + 1) + "); save the file as UTF-8");
  }
}

namespace {

// Opens `path` for reading and checks that it is a regular file.
Fd open_regular(const std::filesystem::path& path, struct stat& st) {
  const std::string where = one_line(path.string());
  // O_NONBLOCK: opening a FIFO must not wait for a writer; a regular file ignores it.
  Fd file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) {
    const int e = errno;
    if (e == ENOENT) throw InputError(where + ": cannot open file: no such file");
    if (e == ELOOP) throw InputError(where + ": a loop of symbolic links");
    throw InputError(where + ": cannot open: " + std::strerror(e));
  }
  if (::fstat(file.fd, &st) != 0) {
    throw InputError(where + ": cannot read: " + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) {
    throw InputError(where + ": only regular files are read, this is " + kind_of(st.st_mode));
  }
  return file;
}

}  // namespace

void check_input_file(const std::filesystem::path& path) {
  struct stat st {};
  (void)open_regular(path, st);
}

std::string read_binary_input_file(const std::filesystem::path& path, std::size_t max_bytes,
                                   const std::string& limit) {
  const std::string where = one_line(path.string());
  struct stat st {};
  const Fd file = open_regular(path, st);
  const auto too_big = [&] { return InputError(where + ": larger than " + limit); };
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) throw too_big();
  std::string bytes;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(file.fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(where + ": cannot read: " + std::strerror(errno));
    }
    if (n == 0) break;
    bytes.append(buf, static_cast<std::size_t>(n));
    if (bytes.size() > max_bytes) throw too_big();  // the file grew while read
  }
  return bytes;
}

std::string read_input_file(const std::filesystem::path& path) {
  std::string text = read_binary_input_file(
      path, kMaxInputBytes,
      "the " + std::to_string(kMaxInputBytes >> 20) + " MiB an input file may have");
  check_text(text, path.string());
  return text;
}

std::vector<std::string> yaml_ids_in(const std::filesystem::path& dir) {
  std::vector<std::string> ids;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.front() == '.' || entry.path().extension() != ".yaml") continue;
    if (is_regular_file_no_throw(entry.path())) ids.push_back(entry.path().stem().string());
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace terramech
