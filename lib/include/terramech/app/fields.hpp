#pragma once
/// @file fields.hpp
/// One table per input struct of a command (Drake's `Serialize` idea): each field's logical
/// name, what it holds, its help and its allowed words. The CLI declares its options from the
/// table, the Python package fills the struct from keyword arguments through it, and check()
/// applies the table's rules for both, so that a command's inputs are named and checked once.
///
/// A field holds the text the user gave (a quantity with its unit, a word, a path), parsed when
/// the command runs; flags are bools and a few pure numbers doubles.

#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "terramech/units/quantity.hpp"

namespace terramech::app {

/// What a field's text is.
enum class FieldKind {
  text,      ///< a word or a spec ("vl2", "golombek:k=0.1")
  path,      ///< a file (or an id of the catalog)
  quantity,  ///< a quantity of Field::quantity (bare numbers SI; angles in degrees)
  whole,     ///< a whole number (a count or a seed)
  flag,      ///< on or off (a bool target)
  number,    ///< a pure number (a double target)
};

/// One input of a command.
struct Field {
  /// The logical name: lower case with `_` for an option (`vehicle_dir`), upper case for the
  /// positional argument (`VEHICLE`).
  std::string_view name;
  FieldKind kind = FieldKind::text;
  /// Where the value goes: a text, the texts of a repeated option, a flag or a number.
  std::variant<std::string*, std::vector<std::string>*, bool*, double*> target;
  std::string_view help;
  QuantityKind quantity = QuantityKind::dimensionless;  ///< of FieldKind::quantity
  std::vector<std::string_view> choices = {};           ///< the allowed words; empty: any
  std::string_view shown_default = {};                  ///< the default as help shows it
  bool required = false;
  /// The names of the fields this one may not be given with.
  std::vector<std::string_view> excludes = {};
};

/// A command's fields, in the order its help lists them.
using Fields = std::vector<Field>;

/// Whether `field` was given (a non-empty text, a set flag; a number always is).
[[nodiscard]] bool given(const Field& field);

/// The field named `name`, or nullptr.
[[nodiscard]] const Field* find_field(const Fields& fields, std::string_view name);

/// Applies the table's rules: every required field given, no two fields that exclude each other
/// both given, every word one of its field's choices.
/// @throws InputError naming the field as the face spells it (terramech/app/face.hpp)
void check(const Fields& fields);

/// `fields` followed by `more`.
[[nodiscard]] Fields operator+(Fields fields, Fields more);

}  // namespace terramech::app
