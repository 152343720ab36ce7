#include "soil/database_journal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>

#include "terramech/error.hpp"
#include "terramech/io/atomic_file.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/message.hpp"

namespace terramech::detail {
namespace fs = std::filesystem;
namespace {

const char* const kJournal = ".terramech.journal";

void fsync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

// Test hook: TERRAMECH_FAILPOINT=after-stage or after-step-N ends the process there, as a
// SIGKILL would, so that the tests can check what a crash leaves.
void failpoint(const std::string& name) {
  const char* point = std::getenv("TERRAMECH_FAILPOINT");
  if (point != nullptr && name == point) ::_exit(70);
}

bool present(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0;
}

void perform(const JournalStep& step) {
  switch (step.kind) {
    case JournalStep::Kind::backup:
      if (present(step.to) || !present(step.from)) return;
      {
        std::error_code ec;
        fs::create_directories(step.to.parent_path(), ec);
      }
      // AT_SYMLINK_FOLLOW: a symlinked soil keeps its target's text, not the link.
      if (::linkat(AT_FDCWD, step.from.c_str(), AT_FDCWD, step.to.c_str(), AT_SYMLINK_FOLLOW) !=
          0) {
        std::error_code ec;
        fs::copy_file(step.from, step.to, ec);
        if (ec) {
          throw InputError(one_line(step.to.string()) +
                           ": cannot keep the previous version: " + ec.message());
        }
      }
      return;
    case JournalStep::Kind::move:
      if (!present(step.from)) return;  // done before a crash
      if (::rename(step.from.c_str(), step.to.c_str()) != 0) {
        throw InputError(one_line(step.to.string()) +
                         ": cannot replace the file: " + std::strerror(errno));
      }
      return;
    case JournalStep::Kind::remove:
      if (present(step.from)) ::unlink(step.from.c_str());
      return;
  }
}

const char* kind_name(JournalStep::Kind k) {
  switch (k) {
    case JournalStep::Kind::backup:
      return "backup";
    case JournalStep::Kind::move:
      return "move";
    case JournalStep::Kind::remove:
      return "remove";
  }
  return "";
}

// The journal: per step "kind\0from\0to\0", then "end\0"; paths are absolute.
std::string encode(const std::vector<JournalStep>& steps) {
  std::string out;
  for (const auto& s : steps) {
    const auto absolute = [](const fs::path& p) {
      if (p.empty()) return std::string();
      std::error_code ec;
      const fs::path a = fs::absolute(p, ec);
      if (ec) {
        throw InputError("cannot make \"" + one_line(p.string()) + "\" absolute: " + ec.message());
      }
      return a.string();
    };
    for (const std::string& field :
         {std::string(kind_name(s.kind)), absolute(s.from), absolute(s.to)}) {
      out += field;
      out += '\0';
    }
  }
  out += "end";
  out += '\0';
  return out;
}

std::vector<JournalStep> decode(const std::string& text, const std::string& origin) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t at = text.find('\0'); at != std::string::npos; at = text.find('\0', start)) {
    fields.push_back(text.substr(start, at - start));
    start = at + 1;
  }
  if (fields.empty() || fields.back() != "end" || fields.size() % 3 != 1) {
    throw InputError(one_line(origin) +
                     ": the journal of an interrupted edit is damaged; "
                     "check the database and remove the file");
  }
  std::vector<JournalStep> steps;
  for (std::size_t k = 0; k + 3 <= fields.size(); k += 3) {
    JournalStep s;
    if (fields[k] == "backup") {
      s.kind = JournalStep::Kind::backup;
    } else if (fields[k] == "move") {
      s.kind = JournalStep::Kind::move;
    } else if (fields[k] == "remove") {
      s.kind = JournalStep::Kind::remove;
    } else {
      throw InputError(one_line(origin) + ": unknown journal step \"" + one_line(fields[k]) +
                       "\"; check the database and remove the file");
    }
    s.from = fields[k + 1];
    s.to = fields[k + 2];
    steps.push_back(std::move(s));
  }
  return steps;
}

void replay(const fs::path& dir, const std::vector<JournalStep>& steps) {
  for (std::size_t k = 0; k < steps.size(); ++k) {
    perform(steps[k]);
    failpoint("after-step-" + std::to_string(k + 1));
  }
  fsync_directory(dir);
  ::unlink((dir / kJournal).c_str());
  fsync_directory(dir);
}

bool stale(const std::string& name) {
  if (name.size() < 2 || name.front() != '.') return false;
  // A journal's temporary file: `..terramech.journal.XXXXXX`, as the atomic-write helper names
  // the temporary file of `.terramech.journal`, or `.terramech.journal.*` of older versions.
  if (name.rfind("." + std::string(kJournal) + ".", 0) == 0) return true;
  if (name.rfind(std::string(kJournal) + ".", 0) == 0) return true;
  return name.find(".yaml.") != std::string::npos;  // `.ID.yaml.XXXXXX`, `.ID.yaml.stage.*`
}

// The journal's bytes (it holds NUL separators, so it is not read as text).
std::string read_journal(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) {
    throw InputError(one_line(path.string()) + ": cannot read the journal of an interrupted " +
                     "edit: " + std::strerror(errno));
  }
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0 || text.size() > kMaxInputBytes) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

}  // namespace

fs::path stage_file(const fs::path& target, const std::string& text) {
  std::string name = ".";
  name.append(target.filename().string()).append(".stage.XXXXXX");
  std::string pattern = (target.parent_path() / name).string();
  const int fd = ::mkstemp(pattern.data());
  const std::string shown = one_line(target.string());
  if (fd < 0) throw InputError(shown + ": cannot stage the new file: " + std::strerror(errno));
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    (void)::fchmod(fd, st.st_mode & 07777);
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    (void)::fchmod(fd, 0666 & ~mask);
  }
  int error = 0;
  for (std::size_t done = 0; done < text.size() && error == 0;) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno != EINTR) error = errno;
    if (n > 0) done += static_cast<std::size_t>(n);
  }
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    ::unlink(pattern.c_str());
    throw InputError(shown + ": cannot stage the new file: " + std::strerror(error));
  }
  return pattern;
}

void commit_journal(const fs::path& dir, const std::vector<JournalStep>& steps) {
  failpoint("after-stage");
  try {
    write_file_atomically(dir / kJournal, encode(steps), "the journal");
  } catch (...) {
    for (const auto& s : steps) {
      if (s.kind == JournalStep::Kind::move) ::unlink(s.from.c_str());  // the staged files
    }
    throw;
  }
  fsync_directory(dir);
  failpoint("after-journal");
  replay(dir, steps);
}

bool has_journal(const fs::path& dir) {
  return present(dir / kJournal);
}

bool has_stale_files(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (stale(entry.path().filename().string())) return true;
  }
  return false;
}

void recover(const fs::path& dir) {
  if (has_journal(dir)) {
    const fs::path journal = dir / kJournal;
    replay(dir, decode(read_journal(journal), journal.string()));
  }
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (stale(name) && entry.is_regular_file(ec)) ::unlink(entry.path().c_str());
  }
}

}  // namespace terramech::detail
