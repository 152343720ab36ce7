#pragma once
// Python values to and from the library's JSON, and Python arguments read as the CLI reads
// its options: each bad argument an InputError whose one line names the argument.

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "terramech/io/json.hpp"

namespace terramech::python {

namespace py = pybind11;

/// JSON as Python objects: objects to dicts in their key order, integers to int, other numbers
/// to float, null to None.
[[nodiscard]] py::object to_python(const json::Value& value);

/// Python objects as JSON, for a study given as a dict: dicts (string or integer keys), lists,
/// tuples, strings, numbers, bools and None, at most 64 dicts and lists deep and a million
/// values in all (the YAML files' limits), with no dict or list inside itself.
/// @param name the argument, which each message names with the path into it ("study: a.b[2]")
/// @throws InputError naming the path and the type of anything else, a cycle, a tree too deep
/// or too large
[[nodiscard]] json::Value from_python(const py::handle& value, const std::string& name);

/// Checks the lists and tuples of the numbers argument `name` before NumPy reads them: at most 32
/// levels deep (NumPy's dimensions) and 2^26 values (kMaxGridCells), none inside itself, so that
/// a list shared at every level or one that contains itself is refused instead of read for ever.
/// Anything else (an array, a number) passes.
/// @throws InputError naming `name`
void check_sequence(const char* name, const py::handle& value);

/// `v` as the CLI writes it: the shortest decimal that reads back as the same double; nan, inf
/// and -inf by name.
[[nodiscard]] std::string number_text(double v);

/// The argument `name` as a string.
/// @throws InputError naming `name` and the type given, when it is not a str
[[nodiscard]] std::string text_argument(const char* name, const py::handle& value);

/// The argument `name` as a path: a str or an os.PathLike, not empty.
/// @throws InputError naming `name` and the type given, otherwise
[[nodiscard]] std::string path_argument(const char* name, const py::handle& value);

/// The argument `name` as a number (a Python or NumPy number).
/// @throws InputError naming `name` and the type given, otherwise
[[nodiscard]] double number_argument(const char* name, const py::handle& value);

/// The word argument `name`, one of `allowed`.
/// @throws InputError naming `name`, the allowed words and the word given
[[nodiscard]] std::string word_argument(const char* name, const py::handle& value,
                                        const std::vector<std::string>& allowed);

/// The type of `value` with its article, for messages ("an int", "a list").
[[nodiscard]] std::string type_name(const py::handle& value);

}  // namespace terramech::python
