#include "fields.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "terramech/app/face.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"

namespace terramech::python {
namespace {

bool is_number(const py::handle& value) {
  return !py::isinstance<py::bool_>(value) &&
         (py::isinstance<py::int_>(value) ||
          py::isinstance(value, py::module_::import("numbers").attr("Real")));
}

// A number for an angle is in radians; one outside [-2 pi, 2 pi] (heading=90) was most likely
// meant in degrees, and is said so in a UserWarning (it is still taken as radians).
void warn_if_degrees(const std::string& keyword, double radians) {
  if (std::abs(radians) <= 2.0 * std::numbers::pi) return;
  const std::string text = keyword + "=" + number_text(radians) + " is taken in radians (" +
                           format_number(radians * 180.0 / std::numbers::pi) +
                           " deg), outside [-2 pi, 2 pi]; an angle in degrees is a string: \"" +
                           number_text(radians) + " deg\"";
  if (PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 1) != 0) throw py::error_already_set();
}

// The text of one value of a field: numbers as the CLI reads them back exactly (SI; an angle
// in radians), strings and paths as they are.
std::string value_text(const app::Field& field, const std::string& keyword,
                       const py::handle& value) {
  if (py::isinstance<py::str>(value)) {
    std::string text = value.cast<std::string>();
    if (text.empty()) {
      throw InputError(keyword + ": must not be an empty string (None leaves it unset)");
    }
    return text;
  }
  if (!field.choices.empty()) {  // a word of the list, never a number
    std::string list;
    for (const std::string_view c : field.choices)
      list += (list.empty() ? "" : ", ") + std::string(c);
    throw InputError(keyword + ": must be a string, got " + type_name(value) + "; one of " + list);
  }
  if (py::isinstance<py::bool_>(value)) {
    throw InputError(keyword + ": must be a number or a string, got a bool");
  }
  if (is_number(value)) {
    const std::string text = py::isinstance<py::int_>(value)
                                 ? py::str(value).cast<std::string>()
                                 : number_text(number_argument(keyword.c_str(), value));
    const bool angle =
        field.kind == app::FieldKind::quantity && field.quantity == QuantityKind::angle;
    if (angle) warn_if_degrees(keyword, number_argument(keyword.c_str(), value));
    return angle ? text + " rad" : text;  // a bare angle is in degrees
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) ||
      py::isinstance<py::dict>(value)) {
    // A list inside the list (a 2-D array), or a dict: not flattened into one line.
    throw InputError(keyword + ": each value must be a number or a string, got " +
                     type_name(value));
  }
  return path_argument(keyword.c_str(), value);
}

}  // namespace

void set_field(const app::Field& field, const py::handle& given) {
  const std::string keyword = app::spelled(field.name);
  if (given.is_none()) return;
  // A NumPy array or scalar as the Python list or number it holds.
  const py::object value = py::hasattr(given, "tolist") && !py::isinstance<py::str>(given)
                               ? given.attr("tolist")()
                               : py::reinterpret_borrow<py::object>(given);
  if (auto* const* flag = std::get_if<bool*>(&field.target)) {
    if (!py::isinstance<py::bool_>(value)) {
      throw InputError(keyword + ": must be True or False, got " + type_name(value));
    }
    **flag = value.cast<bool>();
    return;
  }
  if (auto* const* number = std::get_if<double*>(&field.target)) {
    **number = number_argument(keyword.c_str(), value);
    return;
  }
  if (auto* const* texts = std::get_if<std::vector<std::string>*>(&field.target)) {
    if (py::isinstance<py::dict>(value)) {
      for (const auto& [k, v] : value.cast<py::dict>()) {
        (*texts)->push_back(text_argument((keyword + " key").c_str(), k) + "=" +
                            value_text(field, keyword, v));
      }
    } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
      for (const auto& v : value)
        (*texts)->push_back(value_text(field, keyword, v));
    } else {
      (*texts)->push_back(value_text(field, keyword, value));
    }
    return;
  }
  std::string& text = *std::get<std::string*>(field.target);
  if (py::isinstance<py::dict>(value)) {
    throw InputError(keyword + ": must be a number or a string, got a dict");
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string joined;  // "X,Y" of a single field
    for (const auto& v : value)
      joined += (joined.empty() ? "" : ",") + value_text(field, keyword, v);
    text = joined;
    return;
  }
  text = value_text(field, keyword, value);
}

void set_fields(const std::string& function, const app::Fields& fields, const py::kwargs& kwargs,
                const std::vector<std::string_view>& taken) {
  const auto settable = [&](const app::Field& f) {
    return std::find(taken.begin(), taken.end(), f.name) == taken.end() &&
           !std::isupper(static_cast<unsigned char>(f.name.front()));
  };
  for (const auto& [key, value] : kwargs) {
    const std::string keyword = py::str(key).cast<std::string>();
    const app::Field* field = app::find_field(fields, keyword);
    if (field == nullptr || !settable(*field)) {
      std::string known;
      for (const app::Field& f : fields)
        if (settable(f)) known += (known.empty() ? "" : ", ") + std::string(f.name);
      throw InputError(function + ": unknown option \"" + keyword + "\"; known: " + known);
    }
    set_field(*field, value);
  }
}

void issue_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) {
    const std::string text = app::in_face_words(w);
    if (PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 1) != 0) throw py::error_already_set();
  }
}

}  // namespace terramech::python
