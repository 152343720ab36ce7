#include "terramech/catalog/catalog.hpp"

#include <algorithm>
#include <cstdlib>

#include "io/yaml_fields.hpp"
#include "terramech/error.hpp"
#include "terramech/io/id.hpp"
#include "terramech/io/input_file.hpp"
#include "terramech/io/message.hpp"

namespace terramech::catalog {
namespace fs = std::filesystem;

const char* kind_name(Kind kind) {
  return kind == Kind::soil ? "soil" : "vehicle";
}

bool names_a_file(std::string_view spec) {
  const std::string_view suffix = ".yaml";
  return spec.find('/') != std::string_view::npos ||
         (spec.size() > suffix.size() &&
          spec.compare(spec.size() - suffix.size(), suffix.size(), suffix) == 0);
}

fs::path directory(Kind kind, const std::string& chosen) {
  if (!chosen.empty()) return chosen;
  const bool soil = kind == Kind::soil;
  const char* env = std::getenv(soil ? "TERRAMECH_SOIL_DIR" : "TERRAMECH_VEHICLE_DIR");
  if (env != nullptr && *env != '\0') return env;
  const fs::path project = soil ? TERRAMECH_PROJECT_SOIL_DIR : TERRAMECH_PROJECT_VEHICLE_DIR;
  std::error_code ec;
  if (fs::is_directory(project, ec)) return project;
  return soil ? TERRAMECH_INSTALLED_SOIL_DIR : TERRAMECH_INSTALLED_VEHICLE_DIR;
}

std::vector<std::string> ids_in(const fs::path& dir) {
  return yaml_ids_in(dir);
}

std::string nearest_id(const std::string& id, const std::vector<std::string>& ids) {
  std::string close = detail::nearest(id, ids);
  if (!close.empty() || id.size() < 3) return close;
  for (const auto& candidate : ids) {
    if (candidate.find(id) != std::string::npos || id.find(candidate) != std::string::npos) {
      return candidate;
    }
  }
  return {};
}

fs::path resolve(Kind kind, const std::string& spec, const fs::path& dir, const Words& words,
                 const fs::path& base) {
  const std::string what = kind_name(kind);
  if (names_a_file(spec)) {
    const fs::path file =
        base.empty() || fs::path(spec).is_absolute() ? fs::path(spec) : base / spec;
    if (!is_regular_file_no_throw(file)) {
      throw InputError(words.argument + ": no " + what + " file \"" + one_line(file.string()) +
                       "\"");
    }
    return file;
  }
  // Not a path, so a name: it must not lead out of the directory.
  check_id(spec, words.argument + ": " + what + " id");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError(words.directory + ": \"" + one_line(dir.string()) + "\" is not a directory");
  }
  const fs::path file = dir / (spec + ".yaml");
  if (is_regular_file_no_throw(file)) return file;
  std::string message =
      words.argument + ": unknown " + what + " \"" + spec + "\" in " + one_line(dir.string());
  const auto ids = ids_in(dir);
  if (const std::string close = nearest_id(spec, ids); !close.empty()) {
    message += "; did you mean \"" + close + "\"?";
  } else {
    message += " (run `terramech " + what + " list`; " + std::to_string(ids.size()) + " " + what +
               "s there)";
  }
  throw InputError(message);
}

}  // namespace terramech::catalog
