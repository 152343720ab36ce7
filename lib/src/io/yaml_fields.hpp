#pragma once
// Strict reading of YAML mappings for the file loaders: every key is consumed or reported, every
// error names the file, line and dotted key. Internal to the library.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "terramech/io/nearest.hpp"
#include "terramech/units/quantity.hpp"

namespace terramech::detail {

/// The closest of `candidates` to `word` (terramech/io/nearest.hpp), or empty when none is
/// close.
using ::terramech::nearest;

/// Reads the YAML document in `path`; an unreadable file or bad YAML throws InputError naming
/// the file (and line).
[[nodiscard]] YAML::Node load_yaml_file(const std::filesystem::path& path);

/// Parses YAML text; `origin` names it in errors.
[[nodiscard]] YAML::Node load_yaml_text(std::string_view text, const std::string& origin);

/// What `Fields::finish` does with a key no accessor asked for.
struct UnknownKeys {
  enum class Mode { reject, collect } mode = Mode::reject;
  std::set<std::string> tolerated;  ///< dotted keys accepted as they are (a newer version's)
  std::vector<std::string> found;   ///< collect: every unknown dotted key
};

/// A YAML mapping being read. Keys are declared by the accessors; `finish()` rejects the rest.
class Fields {
 public:
  /// `prefix` is the dotted path of this mapping ("" for the document). `unknown`, when given,
  /// must outlive the Fields and every section of it.
  Fields(YAML::Node node, std::string origin, std::string prefix, UnknownKeys* unknown = nullptr);

  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] std::string string(const std::string& key);
  [[nodiscard]] std::optional<std::string> optional_string(const std::string& key);
  [[nodiscard]] double quantity(const std::string& key, QuantityKind kind,
                                std::optional<double> n = std::nullopt);
  [[nodiscard]] std::optional<double> optional_quantity(const std::string& key, QuantityKind kind,
                                                        std::optional<double> n = std::nullopt);
  [[nodiscard]] int integer(const std::string& key);
  [[nodiscard]] std::optional<int> optional_integer(const std::string& key);
  /// A nested mapping.
  [[nodiscard]] Fields section(const std::string& key);
  [[nodiscard]] std::optional<Fields> optional_section(const std::string& key);
  /// The raw node of `key` (declares it as known).
  [[nodiscard]] YAML::Node node(const std::string& key);

  /// Throws for the first key that no accessor asked for, suggesting the nearest known key.
  void finish(const std::vector<std::string>& also_known = {}) const;

  /// An InputError for `key` of this mapping: `origin:line: prefix.key: message`.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  /// Throws unless `ok`, with "must be <allowed>, got <given>".
  void require(bool ok, const std::string& key, const std::string& allowed,
               const std::string& given) const;

  [[nodiscard]] const std::string& origin() const { return origin_; }
  [[nodiscard]] std::string dotted(const std::string& key) const;
  [[nodiscard]] int line_of(const std::string& key) const;

 private:
  YAML::Node scalar(const std::string& key);
  [[noreturn]] void missing(const std::string& key, const char* what) const;
  YAML::Node node_;
  std::string origin_;
  std::string prefix_;
  std::vector<std::string> known_;
  UnknownKeys* unknown_ = nullptr;
};

/// A value formatted for messages: `"28 deg"` as given.
[[nodiscard]] std::string given(const YAML::Node& node);

}  // namespace terramech::detail
