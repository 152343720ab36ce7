#pragma once
// Keyword arguments into a command's inputs, through the library's table of them
// (terramech/app/fields.hpp): each keyword is a field's name, and its value is read as the CLI
// reads that option (numbers SI, angles in radians, paths as str or os.PathLike).

#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "convert.hpp"
#include "terramech/app/document.hpp"
#include "terramech/app/fields.hpp"
#include "terramech/app/warnings.hpp"

namespace terramech::python {

namespace py = pybind11;

/// Sets field `field` from the Python value `value` (None leaves it unset).
/// @throws InputError naming the keyword, for a value of a type the field does not take
void set_field(const app::Field& field, const py::handle& value);

/// Sets the fields from `kwargs`, each keyword the field of its name. `taken` are the fields
/// the function sets from its own arguments, or which no keyword may set.
/// @param function the Python function, which a message about an unknown keyword names
/// @throws InputError for a keyword that names no field that may be set, or a bad value
void set_fields(const std::string& function, const app::Fields& fields, const py::kwargs& kwargs,
                const std::vector<std::string_view>& taken = {});

/// Issues each warning as a Python UserWarning, in the module's words.
/// @throws py::error_already_set when the warnings filter turns a warning into an error
void issue_warnings(const std::vector<std::string>& warnings);

/// Runs `run` (with the GIL), then issues the warnings it recorded.
template <class Run>
auto with_warnings(Run&& run) -> decltype(run()) {
  (void)app::take_warnings();
  auto result = run();
  issue_warnings(app::take_warnings());
  return result;
}

/// Runs `run` without the GIL (a computation that touches no Python object), then issues the
/// warnings it recorded (terramech/app/warnings.hpp) and returns its result.
template <class Run>
auto without_gil(Run&& run) -> decltype(run()) {
  std::optional<decltype(run())> result;
  {
    const py::gil_scoped_release release;
    (void)app::take_warnings();
    result.emplace(run());
  }
  issue_warnings(app::take_warnings());
  return std::move(*result);
}

/// The JSON document that `run` returns (computed without the GIL), as Python objects.
template <class Run>
py::object json_document(Run&& run) {
  const app::Document document = without_gil(run);
  return to_python(document.json);
}

}  // namespace terramech::python
