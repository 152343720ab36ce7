#pragma once
// Structural checks of a parsed YAML document that yaml-cpp does not make: a key given twice in
// one mapping, an alias that contains itself (which would make every walk of the tree recurse
// without end), and trees too deep or too large to be a terramech file. Internal to the library.

#include <yaml-cpp/yaml.h>

#include <string>

namespace terramech::detail {

/// The deepest nesting accepted, in mappings and lists.
inline constexpr int kMaxYamlDepth = 64;
/// The most nodes a document may expand to (aliases count every time they are used).
inline constexpr long kMaxYamlNodes = 1'000'000;

/// Throws an InputError `origin:line: ...` when `text` holds more than one YAML document: a
/// `---` line after content, or content after a `...` line (document markers start a line, so
/// a line scan finds them). yaml-cpp's LoadAll is not used: it never returns on some inputs.
void check_single_document(const std::string& text, const std::string& origin);

/// Throws an InputError `origin:line: ...` for the first duplicate key, self-containing alias,
/// or a tree deeper than kMaxYamlDepth or larger than kMaxYamlNodes.
void check_yaml_tree(const YAML::Node& root, const std::string& origin);

}  // namespace terramech::detail
