#pragma once
/// @file soil_database.hpp
/// A directory of soil files, edited safely: every edit is validated before anything is
/// written, writes are atomic (a temporary file in the same directory, flushed, then renamed
/// over the old one), the previous version is kept under `.backup/`, and an advisory lock on
/// `.terramech.lock` serialises concurrent edits (waiting a bounded time). Rename and import are
/// all-or-nothing: the new files are staged, then committed through a journal that the next
/// edit completes after a crash (after checking that every step is one of its own, inside the
/// directory: a directory from elsewhere is untrusted input). Edits change the YAML text in place,
/// so the units values were written with, comments, and keys this version does not know survive.
/// Ids are names, never paths (terramech/io/id.hpp): no id reaches a file outside the directory.
/// See docs/safety.md.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "terramech/soil/soil.hpp"

namespace terramech {

/// `KEY=VALUE` assignments with dotted keys (`shear.friction_angle=29 deg`).
using Assignments = std::vector<std::pair<std::string, std::string>>;

/// Parses `KEY=VALUE` words.
/// @throws InputError for a word without `=` or with an empty key
[[nodiscard]] Assignments parse_assignments(const std::vector<std::string>& words);

/// Soil YAML `text` (read from `origin`) with the values of `assignments` set in place, as
/// `soil set` sets them: the units as written, comments and other keys kept. Not validated.
/// @throws InputError when a key names a section or cannot be edited in place
[[nodiscard]] std::string with_assignments(const std::string& text, const Assignments& assignments,
                                           const std::string& origin);

/// A block-style soil YAML document from assignments (`bekker.n=1.1`), in the order given.
[[nodiscard]] std::string yaml_from_assignments(const Assignments& assignments);

/// How long an edit waits for another process's lock by default [s].
inline constexpr double kDefaultLockWait = 5.0;

class SoilDatabase {
 public:
  /// Opens the database; reads nothing and writes nothing. The first edit completes an edit
  /// that a crash interrupted and removes the temporary files of killed edits, under the lock;
  /// reads never do (recovery_pending() tells). `lock_wait_seconds` [s] bounds how long every
  /// edit waits for the lock.
  /// @throws InputError when `directory` is not a directory
  explicit SoilDatabase(std::filesystem::path directory,
                        double lock_wait_seconds = kDefaultLockWait);

  /// True when the directory holds the journal of an edit that a crash interrupted: reads see
  /// the database as the crash left it (a renamed soil under both names, a part of an import)
  /// until the next edit completes it.
  [[nodiscard]] bool recovery_pending() const;

  [[nodiscard]] const std::filesystem::path& directory() const { return directory_; }
  /// Ids of the soil files (`*.yaml`, not hidden), sorted.
  [[nodiscard]] std::vector<std::string> ids() const;
  [[nodiscard]] bool contains(const std::string& id) const;
  [[nodiscard]] std::filesystem::path file_of(const std::string& id) const;
  /// The file's text.
  /// @throws InputError for an unknown id (suggesting a close one)
  [[nodiscard]] std::string text(const std::string& id) const;
  /// @throws InputError for an unknown id or an invalid file
  [[nodiscard]] Soil load(const std::string& id) const;
  /// Every soil file's text, sorted by id, from one state of the directory: read again, for at
  /// most the lock wait (and at least 1 s), while an edit changes the directory during the read,
  /// so that a reader never sees a renamed soil vanish or a part of a commit.
  /// @throws InputError when a file cannot be read, or the directory keeps changing
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> snapshot() const;
  /// One line per problem (file, line, key, message); empty when every file is valid.
  [[nodiscard]] std::vector<std::string> validate_all() const;

  /// Completes an edit that a crash interrupted and removes the temporary files of killed
  /// edits, under the lock, as every edit does first; returns whether there was an edit to
  /// complete.
  /// @throws InputError when the journal holds a step that is not one of a soil edit of this
  ///   directory (nothing is done then), or the lock is held too long
  bool recover();
  /// Adds a soil from YAML text; its id names the new file.
  /// @throws InputError when invalid or when the id exists
  std::string add(const std::string& yaml_text, const std::string& origin);
  /// Sets values; the result must validate, else nothing changes.
  void set(const std::string& id, const Assignments& assignments);
  /// Renames a soil (its file and its id), all or nothing.
  void rename(const std::string& old_id, const std::string& new_id);
  /// Removes a soil; its last version stays in `.backup/`.
  void remove(const std::string& id);

  /// Every soil as CSV: one row per soil, one column per dotted key, values as written.
  [[nodiscard]] std::string export_csv() const;
  /// Every soil file, as one multi-document YAML stream.
  [[nodiscard]] std::string export_yaml() const;
  /// Adds (or with `replace`, replaces) the soils of a CSV written by export_csv. All rows are
  /// validated before any file is written, and the import is all or nothing. Returns the ids
  /// imported.
  std::vector<std::string> import_csv(const std::string& csv_text, const std::string& origin,
                                      bool replace);

 private:
  void write(const std::string& id, const std::string& text) const;
  void backup(const std::string& id) const;
  [[nodiscard]] std::filesystem::path backup_path(const std::string& id) const;
  std::filesystem::path directory_;
  double lock_wait_ = kDefaultLockWait;
};

/// RFC 4180 CSV: parses rows of fields. @throws InputError for an unterminated quote
[[nodiscard]] std::vector<std::vector<std::string>> parse_csv(const std::string& text,
                                                              const std::string& origin);
/// One CSV field, quoted when it must be.
[[nodiscard]] std::string csv_field(const std::string& value);

}  // namespace terramech
