#include "terramech/soil/soil_database.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <set>
#include <thread>

#include "io/directory_sync.hpp"
#include "io/yaml_edit.hpp"
#include "io/yaml_fields.hpp"
#include "soil/database_journal.hpp"
#include "soil/directory_lock.hpp"
#include "terramech/error.hpp"
#include "terramech/io/atomic_file.hpp"
#include "terramech/io/id.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/message.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/soil/soil_schema.hpp"

namespace terramech {
namespace fs = std::filesystem;
namespace {

// An edit in progress: the lock, and a database made consistent (an interrupted commit
// completed, stale temporary files removed).
struct Edit {
  detail::DirectoryLock lock;
  Edit(const fs::path& dir, double wait) : lock(dir, wait) { detail::recover(dir); }
};

std::string timestamp() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return std::to_string(std::chrono::duration_cast<std::chrono::nanoseconds>(now).count());
}

// The canonical column order of the CSV: the soil's text fields, then the parameters of every
// soil in the order of the schema; other keys follow in alphabetical order.
const std::vector<std::string>& csv_order() {
  static const std::vector<std::string> kOrder = [] {
    std::vector<std::string> out = {"id", "name", "source"};
    for (const SoilField& p : soil_schema()) {
      if (p.in_every_soil) out.emplace_back(p.key);
    }
    return out;
  }();
  return kOrder;
}

}  // namespace

Assignments parse_assignments(const std::vector<std::string>& words) {
  Assignments out;
  for (const auto& w : words) {
    const auto eq = w.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("\"" + w + "\" is not KEY=VALUE (e.g. shear.friction_angle=\"29 deg\")");
    }
    out.emplace_back(w.substr(0, eq), w.substr(eq + 1));
  }
  return out;
}

std::string with_assignments(const std::string& text, const Assignments& assignments,
                             const std::string& origin) {
  std::string out = text;
  for (const auto& [key, value] : assignments) {
    if (key == "id") throw InputError("id: change a soil's id with `soil rename`");
    out = detail::set_yaml_value(out, key, value, origin);
  }
  return out;
}

std::string yaml_from_assignments(const Assignments& assignments) {
  return detail::yaml_from_pairs(assignments);
}

SoilDatabase::SoilDatabase(fs::path directory, double lock_wait_seconds)
    : directory_(std::move(directory)), lock_wait_(lock_wait_seconds) {
  std::error_code ec;
  if (!fs::is_directory(directory_, ec)) {
    throw InputError("soil directory \"" + one_line(directory_.string()) + "\" is not a directory");
  }
}

bool SoilDatabase::recovery_pending() const {
  return detail::has_journal(directory_);
}

bool SoilDatabase::recover() {
  detail::DirectoryLock lock(directory_, lock_wait_);
  const bool pending = detail::has_journal(directory_);
  detail::recover(directory_);
  return pending;
}

std::vector<std::string> SoilDatabase::ids() const {
  return yaml_ids_in(directory_);
}

namespace {

// What a reader checks before and after it reads every soil: the directory's time of change,
// the soil files' names and inodes, and whether a journal is there.
struct DirectoryState {
  std::int64_t mtime_ns = 0;
  bool journal = false;
  std::vector<std::pair<std::string, ino_t>> files;
  bool operator==(const DirectoryState&) const = default;
};

DirectoryState directory_state(const fs::path& dir, const std::vector<std::string>& ids) {
  DirectoryState state;
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0) {
    state.mtime_ns = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  }
  state.journal = detail::has_journal(dir);
  for (const auto& id : ids) {
    struct stat f {};
    state.files.emplace_back(id, ::lstat((dir / (id + ".yaml")).c_str(), &f) == 0 ? f.st_ino : 0);
  }
  return state;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> SoilDatabase::snapshot() const {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(std::max(lock_wait_, 1.0));
  for (;;) {
    const std::vector<std::string> listed = ids();
    const DirectoryState before = directory_state(directory_, listed);
    std::vector<std::pair<std::string, std::string>> texts;
    bool vanished = false;
    for (const auto& id : listed) {
      try {
        texts.emplace_back(id, read_input_file(file_of(id)));
      } catch (const InputError&) {
        if (is_regular_file_no_throw(file_of(id))) throw;  // unreadable, not renamed away
        vanished = true;
        break;
      }
    }
    if (!vanished && ids() == listed && directory_state(directory_, listed) == before) {
      return texts;
    }
    if (Clock::now() > deadline) {
      throw InputError("soil directory \"" + one_line(directory_.string()) +
                       "\" kept changing while it was read; try again");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

bool SoilDatabase::contains(const std::string& id) const {
  return is_regular_file_no_throw(file_of(id));
}

fs::path SoilDatabase::file_of(const std::string& id) const {
  check_id(id, "soil id");  // a name, never a path: every id-to-file step goes through here
  return directory_ / (id + ".yaml");
}

std::string SoilDatabase::text(const std::string& id) const {
  if (!contains(id)) {
    std::string message = "unknown soil \"" + id + "\" in " + directory_.string();
    const std::string close = detail::nearest(id, ids());
    if (!close.empty()) message += "; did you mean \"" + close + "\"?";
    throw InputError(message);
  }
  return read_input_file(file_of(id));
}

Soil SoilDatabase::load(const std::string& id) const {
  return parse_soil(text(id), file_of(id).string(), id);
}

std::vector<std::string> SoilDatabase::validate_all() const {
  std::vector<std::string> problems;
  for (const auto& [id, text] : snapshot()) {
    try {
      (void)parse_soil(text, file_of(id).string(), id);
    } catch (const InputError& e) {
      problems.emplace_back(e.what());
    }
  }
  return problems;
}

void SoilDatabase::write(const std::string& id, const std::string& text) const {
  // Atomic, keeps the permissions, and writes through a symbolic link to the file it names.
  write_file_atomically(file_of(id), text, "soil " + id);
}

fs::path SoilDatabase::backup_path(const std::string& id) const {
  return directory_ / ".backup" / (id + "." + timestamp() + ".yaml");
}

void SoilDatabase::backup(const std::string& id) const {
  const fs::path copy = backup_path(id);
  std::error_code ec;
  fs::create_directories(copy.parent_path(), ec);
  // A hard link keeps the old version at no cost; the rename that follows leaves it intact.
  // AT_SYMLINK_FOLLOW: a symlinked soil keeps its target's text, not the link.
  if (::linkat(AT_FDCWD, file_of(id).c_str(), AT_FDCWD, copy.c_str(), AT_SYMLINK_FOLLOW) != 0) {
    fs::copy_file(file_of(id), copy, fs::copy_options::overwrite_existing, ec);
    if (ec) throw InputError(copy.string() + ": cannot keep the previous version");
  }
}

std::string SoilDatabase::add(const std::string& yaml_text, const std::string& origin) {
  const Soil soil = parse_soil(yaml_text, origin);
  check_id(soil.id, "soil id");
  Edit edit(directory_, lock_wait_);
  if (contains(soil.id)) {
    throw InputError(origin + ": soil \"" + soil.id + "\" exists in " + directory_.string() +
                     "; change it with `soil set` or remove it first");
  }
  write(soil.id, yaml_text);
  return soil.id;
}

void SoilDatabase::set(const std::string& id, const Assignments& assignments) {
  check_id(id, "soil id");
  Edit edit(directory_, lock_wait_);
  const std::string origin = file_of(id).string();
  const std::string old_text = text(id);
  std::set<std::string> unknown;
  try {
    for (const auto& k : unknown_soil_keys(old_text, origin))
      unknown.insert(k);
  } catch (const InputError&) {
    // The file is invalid as it is; the edit must make it valid, with no keys tolerated.
  }
  const std::string new_text = with_assignments(old_text, assignments, origin);
  (void)parse_soil(new_text, origin, id, unknown);  // throws: nothing is written
  backup(id);
  write(id, new_text);
}

void SoilDatabase::rename(const std::string& old_id, const std::string& new_id) {
  check_id(old_id, "soil id");
  check_id(new_id, "soil id");
  Edit edit(directory_, lock_wait_);
  const std::string old_text = text(old_id);
  if (contains(new_id)) {
    throw InputError("soil \"" + new_id + "\" exists in " + directory_.string());
  }
  const std::string origin = file_of(new_id).string();
  std::set<std::string> unknown;
  try {
    for (const auto& k : unknown_soil_keys(old_text, origin))
      unknown.insert(k);
  } catch (const InputError&) {
  }
  const std::string new_text = detail::set_yaml_value(old_text, "id", new_id, origin);
  (void)parse_soil(new_text, origin, new_id, unknown);
  // Staged, then committed through the journal: a crash leaves the old soil or the new one.
  using Step = detail::JournalStep;
  const fs::path staged = detail::stage_file(file_of(new_id), new_text);
  detail::commit_journal(directory_, {{Step::Kind::backup, file_of(old_id), backup_path(old_id)},
                                      {Step::Kind::move, staged, file_of(new_id)},
                                      {Step::Kind::remove, file_of(old_id), {}}});
}

void SoilDatabase::remove(const std::string& id) {
  check_id(id, "soil id");
  Edit edit(directory_, lock_wait_);
  (void)text(id);  // unknown id: error
  backup(id);
  fs::remove(file_of(id));
  detail::fsync_directory(directory_);
}

std::string SoilDatabase::export_csv() const {
  std::vector<std::vector<std::pair<std::string, std::string>>> rows;
  std::vector<std::string> extra;
  for (const auto& [id, text] : snapshot()) {
    rows.push_back(detail::flatten_yaml(text, file_of(id).string()));
    for (const auto& kv : rows.back()) {
      if (std::find(csv_order().begin(), csv_order().end(), kv.first) == csv_order().end() &&
          std::find(extra.begin(), extra.end(), kv.first) == extra.end()) {
        extra.push_back(kv.first);
      }
    }
  }
  // The canonical columns, then every other key in alphabetical order, so that an export of
  // an imported export is the same file.
  std::sort(extra.begin(), extra.end());
  std::vector<std::string> columns = csv_order();
  columns.insert(columns.end(), extra.begin(), extra.end());
  std::string out;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c > 0) out += ',';
    out += csv_field(columns[c]);
  }
  out += "\n";
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const auto it = std::find_if(row.begin(), row.end(),
                                   [&](const auto& kv) { return kv.first == columns[c]; });
      if (c > 0) out += ',';
      if (it != row.end()) out += csv_field(it->second);
    }
    out += "\n";
  }
  return out;
}

std::string SoilDatabase::export_yaml() const {
  std::string out;
  for (auto& [id, t] : snapshot()) {
    if (!t.empty() && t.back() != '\n') t += '\n';
    out += "---\n" + t;
  }
  return out;
}

std::vector<std::string> SoilDatabase::import_csv(const std::string& csv_text,
                                                  const std::string& origin, bool replace) {
  const auto rows = parse_csv(csv_text, origin);
  if (rows.empty()) throw InputError(origin + ":1: empty CSV; the first row names the keys");
  const auto& header = rows.front();
  if (std::find(header.begin(), header.end(), "id") == header.end()) {
    throw InputError(origin + ":1: the header has no \"id\" column");
  }
  std::vector<std::pair<std::string, std::string>> soils;  // id, text
  std::set<std::string> seen;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::string where = origin + ":" + std::to_string(r + 1);
    if (rows[r].size() != header.size()) {
      throw InputError(where + ": " + std::to_string(rows[r].size()) + " fields, the header has " +
                       std::to_string(header.size()));
    }
    Assignments pairs;
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (!rows[r][c].empty()) pairs.emplace_back(header[c], rows[r][c]);
    }
    const std::string text = detail::yaml_from_pairs(pairs);
    Soil soil;
    try {
      soil = parse_soil(text, where);
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()));
    }
    check_id(soil.id, "soil id");
    if (!seen.insert(soil.id).second) throw InputError(where + ": soil \"" + soil.id + "\" twice");
    soils.emplace_back(soil.id, text);
  }
  Edit edit(directory_, lock_wait_);
  for (const auto& [id, text] : soils) {
    if (contains(id) && !replace) {
      throw InputError(origin + ": soil \"" + id + "\" exists in " + directory_.string() +
                       " (import with replace to overwrite)");
    }
  }
  // Every soil is staged first (a full disk stops here, with nothing changed), then all are
  // committed through one journal.
  using Step = detail::JournalStep;
  std::vector<fs::path> staged;
  std::vector<Step> steps;
  std::vector<std::string> imported;
  try {
    for (const auto& [id, text] : soils) {
      fs::path target = file_of(id);
      if (fs::is_symlink(target)) {
        std::error_code ec;
        const fs::path resolved = fs::canonical(target, ec);  // a link stays a link
        if (!ec) target = resolved;
      }
      staged.push_back(detail::stage_file(target, text));
      if (contains(id)) steps.push_back({Step::Kind::backup, file_of(id), backup_path(id)});
      steps.push_back({Step::Kind::move, staged.back(), target});
      imported.push_back(id);
    }
  } catch (...) {
    for (const auto& p : staged)
      ::unlink(p.c_str());
    throw;
  }
  detail::commit_journal(directory_, steps);
  return imported;
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text,
                                                const std::string& origin) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false;
  bool any = false;
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !field.empty()) {
        row.push_back(field);
        rows.push_back(row);
      }
      row.clear();
      field.clear();
      any = false;
      ++line;
    } else {
      field += c;
      any = true;
    }
  }
  if (quoted) throw InputError(origin + ":" + std::to_string(line) + ": unterminated quote");
  if (any || !field.empty()) {
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

std::string csv_field(const std::string& value) {
  if (value.find_first_of(",\"\n\r") == std::string::npos && value.front() != ' ' &&
      value.back() != ' ') {
    return value;
  }
  std::string out = "\"";
  for (const char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace terramech
