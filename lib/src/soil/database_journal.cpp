#include "soil/database_journal.hpp"
#include "io/directory_sync.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>

#include "io/failpoint.hpp"
#include "terramech/error.hpp"
#include "terramech/io/atomic_file.hpp"
#include "terramech/io/id.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/message.hpp"

namespace terramech::detail {
namespace fs = std::filesystem;
namespace {

const char* const kJournal = ".terramech.journal";

bool exists_on_disk(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0;
}

// `follow`: a backup of a symlinked soil keeps its target's text (an edit made here), or the
// link itself (a journal found on disk, which must not copy a file from elsewhere).
void perform(const JournalStep& step, bool follow) {
  switch (step.kind) {
    case JournalStep::Kind::backup:
      if (exists_on_disk(step.to) || !exists_on_disk(step.from)) return;
      {
        std::error_code ec;
        fs::create_directories(step.to.parent_path(), ec);
      }
      if (fault("journal-backup") ||
          ::linkat(AT_FDCWD, step.from.c_str(), AT_FDCWD, step.to.c_str(),
                   follow ? AT_SYMLINK_FOLLOW : 0) != 0) {
        std::error_code ec;
        if (fault("journal-backup")) {
          ec = std::make_error_code(std::errc::io_error);
        } else if (follow || !fs::is_symlink(step.from, ec)) {
          fs::copy_file(step.from, step.to, ec);
        } else {
          fs::copy_symlink(step.from, step.to, ec);
        }
        if (ec) {
          throw InputError(one_line(step.to.string()) +
                           ": cannot keep the previous version: " + ec.message());
        }
      }
      return;
    case JournalStep::Kind::move:
      if (!exists_on_disk(step.from)) return;  // done before a crash
      if (fault("journal-move") || ::rename(step.from.c_str(), step.to.c_str()) != 0) {
        throw InputError(one_line(step.to.string()) +
                         ": cannot replace the file: " + std::strerror(errno));
      }
      return;
    case JournalStep::Kind::remove:
      if (exists_on_disk(step.from)) ::unlink(step.from.c_str());
      return;
  }
}

const char* step_kind_name(JournalStep::Kind k) {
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

// The journal: per step "kind\0from\0to\0", then "end\0". A file of the database is written
// as its name in it (`ID.yaml`, `.ID.yaml.stage.XXXXXX`, `.backup/ID.STAMP.yaml`), so that the
// journal stays valid when the directory is moved; any other path (the file a symlinked soil
// names, which an import replaces) is written absolute, and is never replayed from disk.
std::string encode(const fs::path& dir, const std::vector<JournalStep>& steps) {
  const auto field_of = [&dir](const fs::path& p) {
    if (p.empty()) return std::string();
    if (p.parent_path() == dir) return p.filename().string();
    if (p.parent_path() == dir / ".backup") return ".backup/" + p.filename().string();
    std::error_code ec;
    const fs::path a = fs::absolute(p, ec);
    if (ec) {
      throw InputError("cannot make \"" + one_line(p.string()) + "\" absolute: " + ec.message());
    }
    return a.string();
  };
  std::string out;
  for (const auto& s : steps) {
    for (const std::string& field :
         {std::string(step_kind_name(s.kind)), field_of(s.from), field_of(s.to)}) {
      out += field;
      out += '\0';
    }
  }
  out += "end";
  out += '\0';
  return out;
}

[[noreturn]] void damaged(const std::string& origin, const std::string& why) {
  throw InputError(one_line(origin) + ": " + why +
                   "; nothing was replayed: check the database and remove the file");
}

bool same_directory(const fs::path& a, const fs::path& b) {
  struct stat sa {};
  struct stat sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && S_ISDIR(sa.st_mode) &&
         sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

// A field of a journal found on disk as a name in `dir` (`ID.yaml`, `.backup/NAME`), or empty
// when it names a file anywhere else. Journals of older versions hold absolute paths: one in
// the directory itself (the same directory, whatever the path to it) is taken by its name.
std::string name_in(const fs::path& dir, const std::string& field) {
  const fs::path p(field);
  if (p.is_relative()) {
    const auto parts = std::distance(p.begin(), p.end());
    const bool plain = parts == 1 && field != "." && field != "..";
    const bool backup = parts == 2 && *p.begin() == ".backup";
    return plain || backup ? p.lexically_normal().string() : std::string();
  }
  const fs::path parent = p.parent_path();
  if (same_directory(parent, dir)) return p.filename().string();
  if (parent.filename() == ".backup" && same_directory(parent.parent_path(), dir)) {
    return ".backup/" + p.filename().string();
  }
  return {};
}

// `ID.yaml` with a valid id.
bool soil_name(const std::string& name) {
  const std::string suffix = ".yaml";
  return name.size() > suffix.size() && name.compare(name.size() - 5, 5, suffix) == 0 &&
         is_valid_id(std::string_view(name).substr(0, name.size() - suffix.size()));
}

// `.TARGET.stage.XXXXXX`, as stage_file names the new version of `target`.
bool staged_name(const std::string& name, const std::string& target) {
  const std::string head = "." + target + ".stage.";
  if (name.size() != head.size() + 6 || name.compare(0, head.size(), head) != 0) return false;
  return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(head.size()), name.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; });
}

// `.backup/ID.STAMP.yaml` of the soil file `soil` (`ID.yaml`), as backup_path names it.
bool backup_name(const std::string& name, const std::string& soil) {
  const std::string id = soil.substr(0, soil.size() - 5);
  const std::string head = ".backup/" + id + ".";
  if (name.size() <= head.size() + 5 || name.compare(0, head.size(), head) != 0) return false;
  if (name.compare(name.size() - 5, 5, ".yaml") != 0) return false;
  const std::string stamp = name.substr(head.size(), name.size() - head.size() - 5);
  return !stamp.empty() && std::all_of(stamp.begin(), stamp.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) != 0;
  });
}

// The steps of a journal found in `dir`, each checked to be a step that a soil edit of this
// directory writes: a backup of a soil file into `.backup/`, a move of a staged file onto the
// soil file it was staged for, the removal of a soil file. Anything else (a path outside the
// directory, another file of it) is refused before any step is performed.
std::vector<JournalStep> decode(const fs::path& dir, const std::string& text,
                                const std::string& origin) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t at = text.find('\0'); at != std::string::npos; at = text.find('\0', start)) {
    fields.push_back(text.substr(start, at - start));
    start = at + 1;
  }
  if (fields.empty() || fields.back() != "end" || fields.size() % 3 != 1 || start != text.size()) {
    damaged(origin, "the journal of an interrupted edit is damaged");
  }
  std::vector<JournalStep> steps;
  for (std::size_t k = 0; k + 3 <= fields.size(); k += 3) {
    const std::string step = "step " + std::to_string(k / 3 + 1) + " (" + one_line(fields[k]) +
                             " \"" + one_line(fields[k + 1]) + "\" \"" + one_line(fields[k + 2]) +
                             "\")";
    const std::string from = name_in(dir, fields[k + 1]);
    const std::string to = fields[k + 2].empty() ? std::string() : name_in(dir, fields[k + 2]);
    JournalStep s;
    bool valid = false;
    if (fields[k] == "backup") {
      s.kind = JournalStep::Kind::backup;
      valid = soil_name(from) && backup_name(to, from);
    } else if (fields[k] == "move") {
      s.kind = JournalStep::Kind::move;
      valid = soil_name(to) && staged_name(from, to);
    } else if (fields[k] == "remove") {
      s.kind = JournalStep::Kind::remove;
      valid = soil_name(from) && fields[k + 2].empty();
    } else {
      damaged(origin, "unknown journal " + step);
    }
    if (!valid) {
      damaged(origin, step + " is not a step of a soil edit in " + one_line(dir.string()) +
                          " (a backup of ID.yaml into .backup/, a move of .ID.yaml.stage.XXXXXX "
                          "onto ID.yaml, or the removal of ID.yaml)");
    }
    s.from = dir / from;
    if (!to.empty()) s.to = dir / to;
    steps.push_back(std::move(s));
  }
  struct stat st {};
  if (::lstat((dir / ".backup").c_str(), &st) == 0 && !S_ISDIR(st.st_mode)) {
    damaged(origin, one_line((dir / ".backup").string()) + " is not a directory");
  }
  return steps;
}

void replay(const fs::path& dir, const std::vector<JournalStep>& steps, bool follow) {
  for (std::size_t k = 0; k < steps.size(); ++k) {
    perform(steps[k], follow);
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
    const ssize_t n =
        fault("stage-write") ? -1 : ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno != EINTR) error = errno;
    if (n > 0) done += static_cast<std::size_t>(n);
  }
  if (error == 0 && (fault("stage-fsync") || ::fsync(fd) != 0)) error = errno;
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
    write_file_atomically(dir / kJournal, encode(dir, steps), "the journal");
  } catch (...) {
    for (const auto& s : steps) {
      if (s.kind == JournalStep::Kind::move) ::unlink(s.from.c_str());  // the staged files
    }
    throw;
  }
  fsync_directory(dir);
  failpoint("after-journal");
  replay(dir, steps, true);
}

bool has_journal(const fs::path& dir) {
  return exists_on_disk(dir / kJournal);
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
    replay(dir, decode(dir, read_journal(journal), journal.string()), false);
  }
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (stale(name) && entry.is_regular_file(ec)) ::unlink(entry.path().c_str());
  }
}

}  // namespace terramech::detail
