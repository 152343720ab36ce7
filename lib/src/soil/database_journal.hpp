#pragma once
// All-or-nothing edits of a soil database that touch more than one file (rename, import): the
// new files are staged beside their targets, a journal of idempotent steps is written
// atomically, then the steps are performed and the journal removed. A crash before the journal
// leaves only stale staged files; a crash after it leaves a journal that recover() completes on
// the next open. Every function here runs under the database lock. Internal to the library.

#include <filesystem>
#include <string>
#include <vector>

namespace terramech::detail {

/// One step of a commit; each can be replayed after a crash.
struct JournalStep {
  enum class Kind {
    backup,  ///< hard-link `from` to `to`, unless `to` exists or `from` does not
    move,    ///< rename `from` over `to`, unless `from` is gone (done)
    remove,  ///< unlink `from`, if it is there
  };
  Kind kind = Kind::move;
  std::filesystem::path from;
  std::filesystem::path to;
};

/// Writes `text` to a new hidden file beside `target` (`.NAME.stage.XXXXXX`), synced, with
/// `target`'s permissions when it exists; returns its path.
/// @throws InputError when it cannot be written in full (nothing is left behind)
[[nodiscard]] std::filesystem::path stage_file(const std::filesystem::path& target,
                                               const std::string& text);

/// Writes the journal of `steps` in `dir`, performs them and removes the journal.
/// @throws InputError when the journal cannot be written (then nothing has changed)
void commit_journal(const std::filesystem::path& dir, const std::vector<JournalStep>& steps);

/// True when `dir` holds the journal of an interrupted commit.
[[nodiscard]] bool has_journal(const std::filesystem::path& dir);

/// True when `dir` holds temporary or staged files of killed edits (or of a running one).
[[nodiscard]] bool has_stale_files(const std::filesystem::path& dir);

/// Completes an interrupted commit, then removes the temporary and staged files that killed
/// edits left in `dir` (hidden files named `.*.yaml.*` and `.terramech.journal.*`).
void recover(const std::filesystem::path& dir);

}  // namespace terramech::detail
