#pragma once
/// @file catalog.hpp
/// Soils and vehicles by id or by path: the one place that decides what an argument names, which
/// directory an id is looked up in, where a relative path starts, and which id a misspelt one
/// most likely means. The CLI, the Python package and study files all resolve through here, so
/// `--soil x`, `terramech.report(soil="x")` and `soils: [x]` in a study find the same file.
///
/// - An argument that contains `/` or ends in `.yaml` is a path; anything else is an id, a name
///   (terramech/io/id.hpp) that never leads out of its directory.
/// - Ids are looked up in the directory given (`--soil-dir`), else `$TERRAMECH_SOIL_DIR` (or
///   `$TERRAMECH_VEHICLE_DIR`), else the project's `soils/` (`vehicles/`) when it exists, else
///   the installed one.
/// - A relative path is taken from the folder of the file that names it (a study), or from the
///   working directory for a command-line argument.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace terramech::catalog {

/// What a catalog entry is.
enum class Kind { soil, vehicle };

/// "soil" or "vehicle".
[[nodiscard]] const char* kind_name(Kind kind);

/// True when `spec` names a file (it contains `/` or ends in `.yaml`), false for an id.
[[nodiscard]] bool names_a_file(std::string_view spec);

/// The directory ids of `kind` are looked up in: `chosen` when not empty, else the environment
/// variable, else the project's folder when it exists, else the installed one.
[[nodiscard]] std::filesystem::path directory(Kind kind, const std::string& chosen = {});

/// The ids of the entries in `dir` (its `*.yaml` regular files, not hidden), sorted; empty when
/// `dir` cannot be read.
[[nodiscard]] std::vector<std::string> ids_in(const std::filesystem::path& dir);

/// The id that a misspelt `id` most likely means: the nearest of `ids` by edit distance (at most
/// a third of its length, and at least 2), else one that contains it or that it contains; empty
/// when none is close.
[[nodiscard]] std::string nearest_id(const std::string& id, const std::vector<std::string>& ids);

/// How a face names the argument and the directory in messages: `--soil` and `--soil-dir` for
/// the CLI, `soil` and `soil_dir` for Python, `soils[0]` in a study.
struct Words {
  std::string argument;
  std::string directory;
};

/// The existing file that `spec` names: a path (a relative one from `base` when `base` is not
/// empty), or the id's file in `dir`.
/// @throws InputError naming `words.argument`: no such file; an id that is not a name; `dir`
///   that is not a directory; an unknown id, with the nearest id or the number of entries there
[[nodiscard]] std::filesystem::path resolve(Kind kind, const std::string& spec,
                                            const std::filesystem::path& dir, const Words& words,
                                            const std::filesystem::path& base = {});

}  // namespace terramech::catalog
