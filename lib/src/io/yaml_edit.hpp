#pragma once
// Editing YAML as text, so that an edit changes only the value it sets and everything else of
// the file (comments, layout, units as written, keys this version does not know) survives.
// Internal to the library.

#include <string>
#include <utility>
#include <vector>

namespace terramech::detail {

/// `text` with the value at `dotted_key` replaced by `value` (written as a YAML scalar,
/// quoted when it must be; with `boolean`, `value` is `true` or `false` and written plain, a
/// YAML boolean), or added when missing (with any missing sections, in block style).
/// Under the `assumed` and `uncertainty` sections the parameter name is one key although it
/// contains dots (`assumed.shear.cohesion`), and under `provenance` the dotted key of a value
/// (`provenance.wheels.width`, `provenance.wheels.width.derived`).
/// @throws InputError when the key names a section, or a value cannot be edited in place
[[nodiscard]] std::string set_yaml_value(const std::string& text, const std::string& dotted_key,
                                         const std::string& value, const std::string& origin,
                                         bool boolean = false);

/// `text` with the last key of `dotted_key` (which must exist, as a plain scalar) renamed to
/// `new_name`, its value and everything else as they were (`uncertainty.<param>.plus_minus` to
/// `sd`).
/// @throws InputError when the key is missing or not written as a plain scalar
[[nodiscard]] std::string rename_yaml_key(const std::string& text, const std::string& dotted_key,
                                          const std::string& new_name, const std::string& origin);

/// Every scalar of a YAML document as (dotted key, text as written), in document order, with
/// the same key convention as set_yaml_value.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> flatten_yaml(
    const std::string& text, const std::string& origin);

/// A block-style YAML document from (dotted key, value) pairs, in the order given (sections in
/// the order of their first key).
[[nodiscard]] std::string yaml_from_pairs(
    const std::vector<std::pair<std::string, std::string>>& pairs);

/// `value` as a YAML scalar: plain when that reads back the same, double-quoted otherwise.
[[nodiscard]] std::string yaml_scalar(const std::string& value);

}  // namespace terramech::detail
