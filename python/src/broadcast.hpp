#pragma once
// NumPy broadcasting for the calculators: the arguments broadcast to one shape, walked in C order
// without the GIL, and the output arrays of that shape.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

namespace terramech::python {

namespace py = pybind11;

// One broadcast input: its data and byte strides over the common shape.
struct Input {
  py::array_t<double> array;  // keeps the view alive
  const char* data = nullptr;
  std::vector<py::ssize_t> strides;
};

// The inputs broadcast together (numpy.broadcast_arrays: a ValueError names mismatched shapes).
struct Broadcast {
  std::vector<py::ssize_t> shape;
  py::ssize_t size = 1;
  std::vector<Input> inputs;
};

/// The arguments `args` (name, value) as float64 arrays broadcast together, as
/// numpy.broadcast_arrays broadcasts them.
/// @throws InputError naming an argument that is not numbers, or naming every shape when the
/// shapes do not broadcast
[[nodiscard]] Broadcast broadcast(const std::vector<std::pair<const char*, py::object>>& args);

// Walks the broadcast shape in C order, yielding each input's value at each element.
class Cursor {
 public:
  explicit Cursor(const Broadcast& b)
      : b_(b), index_(b.shape.size(), 0), offset_(b.inputs.size()) {}
  [[nodiscard]] double operator[](std::size_t input) const {
    return *reinterpret_cast<const double*>(b_.inputs[input].data + offset_[input]);
  }
  void next() {
    for (std::size_t d = b_.shape.size(); d-- > 0;) {
      if (++index_[d] < b_.shape[d]) {
        for (std::size_t k = 0; k < offset_.size(); ++k)
          offset_[k] += b_.inputs[k].strides[d];
        return;
      }
      index_[d] = 0;
      for (std::size_t k = 0; k < offset_.size(); ++k)
        offset_[k] -= b_.inputs[k].strides[d] * (b_.shape[d] - 1);
    }
  }

 private:
  const Broadcast& b_;
  std::vector<py::ssize_t> index_;
  std::vector<py::ssize_t> offset_;
};

// Output arrays of the broadcast shape, by key in the JSON's order.
struct Outputs {
  std::vector<std::string> keys;
  std::vector<py::array_t<double>> arrays;
  std::vector<double*> data;
  py::array_t<bool> valid, immobilised;
  bool* valid_data = nullptr;
  bool* immobilised_data = nullptr;

  Outputs(const std::vector<py::ssize_t>& shape, std::vector<std::string> names)
      : keys(std::move(names)), valid(shape), immobilised(shape) {
    for (std::size_t k = 0; k < keys.size(); ++k) {
      arrays.emplace_back(shape);
      data.push_back(arrays.back().mutable_data());
    }
    valid_data = valid.mutable_data();
    immobilised_data = immobilised.mutable_data();
  }
  /// The arrays as a dict, with `valid` and `immobilised` last.
  [[nodiscard]] py::dict to_dict() const {
    py::dict d;
    for (std::size_t k = 0; k < keys.size(); ++k)
      d[py::str(keys[k])] = arrays[k];
    d["valid"] = valid;
    d["immobilised"] = immobilised;
    return d;
  }
};

}  // namespace terramech::python
