#include "broadcast.hpp"

#include <string>

#include "convert.hpp"
#include "terramech/error.hpp"

namespace terramech::python {

Broadcast broadcast(const std::vector<std::pair<const char*, py::object>>& args) {
  py::module_ np = py::module_::import("numpy");
  py::list arrays;
  for (const auto& [name, value] : args) {
    const std::string what = std::string(name) + ": must be a number or an array of numbers";
    if (value.is_none()) throw InputError(what + ", got None");
    py::object a;
    try {
      // Numbers only: not bools, strings, complex numbers or objects, which float64 would take.
      check_sequence(name, value);
      const py::object given = np.attr("asarray")(value);
      const std::string kind = py::str(given.attr("dtype").attr("kind")).cast<std::string>();
      if (kind != "i" && kind != "u" && kind != "f") {
        throw InputError(what + ", got " +
                         (kind == "b"   ? std::string("a bool")
                          : kind == "c" ? std::string("a complex number")
                          : kind == "U" || kind == "S"
                              ? std::string("a string")
                              : "dtype " + py::str(given.attr("dtype")).cast<std::string>()));
      }
      a = np.attr("asarray")(given, py::arg("dtype") = np.attr("float64"));
    } catch (py::error_already_set& e) {
      throw InputError(what);
    }
    arrays.append(a);
  }
  py::object views;
  try {
    views = np.attr("broadcast_arrays")(*arrays);
  } catch (py::error_already_set& e) {
    std::string shapes;
    for (std::size_t k = 0; k < args.size(); ++k) {
      shapes += (k ? ", " : "") + std::string(args[k].first) + " " +
                py::str(arrays[k].attr("shape")).cast<std::string>();
    }
    throw InputError("the arrays do not broadcast to one shape: " + shapes);
  }
  Broadcast b;
  for (const auto& view : views) {
    Input in;
    in.array = py::reinterpret_borrow<py::array_t<double>>(view);
    in.data = reinterpret_cast<const char*>(in.array.data());
    for (py::ssize_t d = 0; d < in.array.ndim(); ++d)
      in.strides.push_back(in.array.strides(d));
    if (b.inputs.empty()) {
      for (py::ssize_t d = 0; d < in.array.ndim(); ++d)
        b.shape.push_back(in.array.shape(d));
    }
    b.inputs.push_back(std::move(in));
  }
  for (const auto n : b.shape)
    b.size *= n;
  return b;
}

}  // namespace terramech::python
