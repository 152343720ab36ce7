#include "convert.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"

namespace terramech::python {

py::object to_python(const json::Value& v) {
  switch (v.type()) {
    case json::Value::value_t::null:
      return py::none();
    case json::Value::value_t::boolean:
      return py::bool_(v.get<bool>());
    case json::Value::value_t::number_integer:
      return py::int_(v.get<std::int64_t>());
    case json::Value::value_t::number_unsigned:
      return py::int_(v.get<std::uint64_t>());
    case json::Value::value_t::number_float:
      return py::float_(v.get<double>());
    case json::Value::value_t::string:
      return py::str(v.get_ref<const std::string&>());
    case json::Value::value_t::array: {
      py::list list(v.size());
      std::size_t k = 0;
      for (const auto& e : v)
        list[k++] = to_python(e);
      return list;
    }
    case json::Value::value_t::object: {
      py::dict dict;
      for (const auto& [key, e] : v.items())
        dict[py::str(key)] = to_python(e);
      return dict;
    }
    default:
      return py::none();
  }
}

namespace {

// As the YAML checks bound a file (lib/src/io/yaml_checks.hpp): at most 64 nested dicts and
// lists, and at most a million values, so that a dict nested 30,000 deep or one list shared at
// every level of 64 cannot exhaust the stack or the memory.
constexpr std::size_t kMaxDepth = 64;
constexpr long kMaxValues = 1'000'000;

// `text` cut to at most 80 characters, for a path into the data in a message.
std::string shortened(const std::string& text) {
  return text.size() <= 80 ? text : text.substr(0, 38) + "..." + text.substr(text.size() - 39);
}

// The text of a Python int too large for 64 bits, at most 30 digits (Python refuses str() of
// more than 4300 digits).
std::string long_int_text(const py::handle& o) {
  try {
    return py::str(o).cast<std::string>().substr(0, 30);
  } catch (const py::error_already_set&) {
    return "of more than 4300 digits";
  }
}

// Python data as JSON: a tree of dicts, lists, tuples, strings, numbers, bools and None, walked
// with strong references to every item (a dict or list changed while it is read cannot free
// what is being read), no deeper than kMaxDepth, with no container inside itself.
class JsonOf {
 public:
  explicit JsonOf(std::string name) : name_(std::move(name)) {}

  // `o` as JSON; `at` names where it is in the data, for messages ("slopes[2]").
  json::Value operator()(const py::handle& o, const std::string& at) {
    if (++values_ > kMaxValues) {
      fail(at, "more than " + std::to_string(kMaxValues) + " values");
    }
    if (o.is_none()) return nullptr;
    if (py::isinstance<py::bool_>(o)) return o.cast<bool>();
    if (py::isinstance<py::int_>(o)) {
      int overflow = 0;
      const long long v = PyLong_AsLongLongAndOverflow(o.ptr(), &overflow);
      if (overflow != 0) {
        fail(at, "the whole number " + long_int_text(o) + " is out of range (at most 19 digits)");
      }
      return static_cast<std::int64_t>(v);
    }
    if (py::isinstance<py::float_>(o)) {
      const double v = o.cast<double>();
      if (!std::isfinite(v)) fail(at, "must be finite, got " + number_text(v));
      return v;
    }
    if (py::isinstance<py::str>(o)) return o.cast<std::string>();
    const bool dict = py::isinstance<py::dict>(o);
    if (!dict && !py::isinstance<py::list>(o) && !py::isinstance<py::tuple>(o)) {
      fail(at, "cannot write " + type_name(o) + " into a " + name_ +
                   "; use dicts, lists, strings and numbers");
    }
    if (path_.size() >= kMaxDepth) {
      fail(at, "nested deeper than " + std::to_string(kMaxDepth) + " levels of dicts and lists");
    }
    for (std::size_t k = 0; k < path_.size(); ++k) {
      if (path_[k].first == o.ptr()) {
        fail(at, std::string(dict ? "a dict" : "a list") + " that contains itself (it is " +
                     (path_[k].second.empty() ? name_ : shortened(path_[k].second)) +
                     "); give a tree");
      }
    }
    path_.emplace_back(o.ptr(), at);
    json::Value out = dict ? json::Value::object() : json::Value::array();
    if (dict) {
      // The (key, value) pairs as they are now, each held by the list.
      const auto items = py::reinterpret_steal<py::list>(PyDict_Items(o.ptr()));
      if (!items) throw py::error_already_set();
      for (const auto& item : items) {
        const py::handle k = PyTuple_GET_ITEM(item.ptr(), 0);
        if (!py::isinstance<py::str>(k) &&
            !(py::isinstance<py::int_>(k) && !py::isinstance<py::bool_>(k))) {
          fail(at, "a key must be a string, got " + type_name(k));
        }
        const std::string key =
            py::isinstance<py::str>(k) ? k.cast<std::string>() : long_int_text(k);
        out[key] = (*this)(PyTuple_GET_ITEM(item.ptr(), 1), at.empty() ? key : at + "." + key);
      }
    } else {
      // The items as they are now, each held by the tuple.
      const auto items = py::reinterpret_steal<py::tuple>(PySequence_Tuple(o.ptr()));
      if (!items) throw py::error_already_set();
      std::size_t k = 0;
      for (const auto& v : items)
        out.push_back((*this)(v, at + "[" + std::to_string(k++) + "]"));
    }
    path_.pop_back();
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& at, const std::string& what) const {
    throw InputError((at.empty() ? name_ : name_ + ": " + shortened(at)) + ": " + what);
  }

  std::string name_;
  long values_ = 0;
  std::vector<std::pair<const PyObject*, std::string>> path_;  // the containers `o` is in
};

// Walks the lists and tuples of a numbers argument, as NumPy would read them, no deeper than
// NumPy's 32 dimensions and over at most kMaxGridCells values, with none inside itself.
class SequenceCheck {
 public:
  explicit SequenceCheck(const char* name) : name_(name) {}

  void operator()(const py::handle& o) {
    if (++values_ > kMaxListValues) {
      fail("more than " + std::to_string(kMaxListValues) + " values in its lists");
    }
    if (!py::isinstance<py::list>(o) && !py::isinstance<py::tuple>(o)) return;
    if (path_.size() >= kMaxListDepth) {
      fail("lists nested deeper than " + std::to_string(kMaxListDepth) + " levels");
    }
    if (std::find(path_.begin(), path_.end(), o.ptr()) != path_.end()) {
      fail("a list that contains itself");
    }
    path_.push_back(o.ptr());
    const auto items = py::reinterpret_steal<py::tuple>(PySequence_Tuple(o.ptr()));
    if (!items) throw py::error_already_set();
    for (const auto& v : items)
      (*this)(v);
    path_.pop_back();
  }

 private:
  static constexpr std::size_t kMaxListDepth = 32;
  static constexpr long kMaxListValues = 1L << 26;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(std::string(name_) + ": " + what);
  }

  const char* name_;
  long values_ = 0;
  std::vector<const PyObject*> path_;
};

}  // namespace

void check_sequence(const char* name, const py::handle& value) {
  SequenceCheck check(name);
  check(value);
}

json::Value from_python(const py::handle& o, const std::string& name) {
  return JsonOf(name)(o, "");
}

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return round_trip_number(v);
}

std::string type_name(const py::handle& value) {
  const std::string name = py::str(py::type::of(value).attr("__name__")).cast<std::string>();
  const bool vowel =
      (!name.empty() && std::string("aeiouAEIOU").find(name[0]) != std::string::npos) ||
      name.starts_with("nd");  // "an ndarray"
  return (vowel ? "an " : "a ") + name;
}

std::string text_argument(const char* name, const py::handle& value) {
  if (!py::isinstance<py::str>(value)) {
    throw InputError(std::string(name) + ": must be a string, got " + type_name(value));
  }
  return value.cast<std::string>();
}

std::string path_argument(const char* name, const py::handle& value) {
  if (py::isinstance<py::str>(value)) {
    std::string path = value.cast<std::string>();
    if (path.empty()) throw InputError(std::string(name) + ": must be a path, got \"\"");
    if (path.find('\0') != std::string::npos) {
      throw InputError(std::string(name) + ": a path cannot hold a NUL character");
    }
    return path;
  }
  const py::module_ os = py::module_::import("os");
  if (py::isinstance(value, os.attr("PathLike"))) {
    const py::object path = os.attr("fspath")(value);
    if (py::isinstance<py::str>(path)) return path.cast<std::string>();
  }
  throw InputError(std::string(name) + ": must be a path (a str or an os.PathLike), got " +
                   type_name(value));
}

double number_argument(const char* name, const py::handle& value) {
  const py::module_ numbers = py::module_::import("numbers");
  if (py::isinstance<py::bool_>(value) || !py::isinstance(value, numbers.attr("Real"))) {
    throw InputError(std::string(name) + ": must be a number, got " + type_name(value));
  }
  try {
    return py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
  } catch (const py::error_already_set&) {  // an int too large for a double
    throw InputError(std::string(name) + ": must be a finite number, got " +
                     py::str(value).cast<std::string>().substr(0, 30));
  }
}

std::string word_argument(const char* name, const py::handle& value,
                          const std::vector<std::string>& allowed) {
  const std::string word = text_argument(name, value);
  for (const auto& a : allowed) {
    if (word == a) return word;
  }
  std::string list;
  for (const auto& a : allowed)
    list += (list.empty() ? "" : ", ") + a;
  throw InputError(std::string(name) + ": must be one of " + list + ", got \"" + word + "\"");
}

}  // namespace terramech::python
