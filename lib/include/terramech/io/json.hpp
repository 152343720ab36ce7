#pragma once
/// @file json.hpp
/// The JSON value of the machine-readable outputs (docs/json.md): nlohmann/json's
/// `ordered_json`, which keeps object keys in insertion order, under the names the writers use.
/// Numbers are written by nlohmann/json in a form that reads back to the same double; a
/// non-finite number never reaches the output: dump() and dump_to() throw instead.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace terramech::json {

/// A JSON value: null, boolean, number (integer or double), string, array or object (keys in
/// insertion order).
using Value = nlohmann::ordered_json;
/// The items of a JSON array.
using Array = Value::array_t;
/// The members of a JSON object, in insertion order (a vector of key-value pairs:
/// `emplace_back(key, value)` appends).
using Object = Value::object_t;

/// An empty object with room for `capacity` members (reserving up front also keeps GCC 12's
/// -Warray-bounds false positive on a first emplace_back quiet).
[[nodiscard]] inline Object object(std::size_t capacity = 8) {
  Object o;
  o.reserve(capacity);
  return o;
}

/// Throws unless every number in `v` (recursively) is finite.
/// @throws InputError for an infinite or NaN number, saying the input is outside the range the
///   models handle
void require_finite(const Value& v);

/// `v` as indented JSON (two spaces per level, `"key": value`, `[]` and `{}` when empty) with a
/// final newline. Invalid UTF-8 in a string is written as U+FFFD.
/// @throws InputError for a non-finite number
[[nodiscard]] std::string dump(const Value& v);

/// Appends `v` to `out` as dump() writes it, but as if nested `indent` levels deep (every line
/// after the first indented by 2 `indent` spaces) and with no final newline: for streaming the
/// items of a large array one at a time.
/// @throws InputError for a non-finite number
void dump_to(std::string& out, const Value& v, int indent);

/// The shortest decimal text that reads back to `x` ("0" for both zeros), for the CSV and text
/// writers that print a number outside a JSON value.
/// @throws InputError for a non-finite `x`
[[nodiscard]] std::string number(double x);

}  // namespace terramech::json
