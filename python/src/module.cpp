// The `terramech` Python module (docs/python.md): the soil and vehicle loaders, the wheel and
// track calculators over NumPy arrays that broadcast, and the CLI's report and mfp as Python
// objects. Every figure comes from the same library calls as the CLI's, so that Python and
// `terramech ... --format json` give the same bits.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../../cli/common.hpp"
#include "../../cli/compare_command.hpp"
#include "../../cli/mfp_command.hpp"
#include "../../cli/report_command.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/json.hpp"
#include "terramech/models/rigid_wheel.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/models/track.hpp"
#include "terramech/models/wong_reece.hpp"
#include "terramech/report/report.hpp"
#include "terramech/synthesis/study.hpp"
#include "terramech/synthesis/synthesis.hpp"
#include "terramech/synthesis/synthesis_report.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

namespace py = pybind11;
using namespace terramech;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A loaded soil with how it was named, so that a report can name it again.
struct PySoil {
  Soil soil;
};

// A loaded vehicle.
struct PyVehicle {
  Vehicle vehicle;
};

// JSON to Python: objects to dicts in their key order, integers to int, other numbers to float.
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

// Python to JSON, for a study given as a dict (dicts, lists, strings, numbers, bools, None).
json::Value from_python(const py::handle& o) {
  if (o.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(o)) return o.cast<bool>();
  if (py::isinstance<py::int_>(o)) return o.cast<std::int64_t>();
  if (py::isinstance<py::float_>(o)) return o.cast<double>();
  if (py::isinstance<py::str>(o)) return o.cast<std::string>();
  if (py::isinstance<py::dict>(o)) {
    json::Value out = json::Value::object();
    for (const auto& [k, v] : o.cast<py::dict>())
      out[py::str(k).cast<std::string>()] = from_python(v);
    return out;
  }
  if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) {
    json::Value out = json::Value::array();
    for (const auto& v : o)
      out.push_back(from_python(v));
    return out;
  }
  throw InputError("study: cannot write a Python " +
                   py::str(py::type::of(o).attr("__name__")).cast<std::string>() +
                   " into a study; use dicts, lists, strings and numbers");
}

std::string dir_or_empty(const std::optional<std::string>& dir) {
  return dir.value_or("");
}

std::string soil_spec(const py::handle& soil) {
  if (py::isinstance<py::str>(soil)) return soil.cast<std::string>();
  if (py::isinstance(soil, py::module_::import("os").attr("PathLike"))) {
    return py::str(py::module_::import("os").attr("fspath")(soil)).cast<std::string>();
  }
  throw InputError("soil: must be a Soil (terramech.load_soil), an id or a path");
}

// The soil named by a Soil object, an id or a path.
Soil resolve_soil(const py::handle& soil, const std::optional<std::string>& soil_dir) {
  if (py::isinstance<PySoil>(soil)) return soil.cast<const PySoil&>().soil;
  return cli::find_soil(soil_spec(soil), dir_or_empty(soil_dir));
}

Vehicle resolve_vehicle(const py::handle& vehicle, const std::optional<std::string>& vehicle_dir) {
  if (py::isinstance<PyVehicle>(vehicle)) return vehicle.cast<const PyVehicle&>().vehicle;
  if (py::isinstance<py::str>(vehicle) ||
      py::isinstance(vehicle, py::module_::import("os").attr("PathLike"))) {
    const std::string spec =
        py::str(py::module_::import("os").attr("fspath")(vehicle)).cast<std::string>();
    return cli::find_vehicle(spec, dir_or_empty(vehicle_dir));
  }
  throw InputError("vehicle: must be a Vehicle (terramech.load_vehicle), an id or a path");
}

json::Value soil_json(const Soil& s) {
  auto o = json::object();
  o.emplace_back("id", s.id);
  o.emplace_back("name", s.name);
  o.emplace_back("source", s.source);
  o.emplace_back("density", s.density);
  auto bekker = json::object();
  bekker.emplace_back("n", s.bekker.n);
  bekker.emplace_back("k_c", s.bekker.k_c);
  bekker.emplace_back("k_phi", s.bekker.k_phi);
  if (s.bekker.width) bekker.emplace_back("width", *s.bekker.width);
  o.emplace_back("bekker", std::move(bekker));
  auto shear = json::object();
  shear.emplace_back("cohesion", s.shear.cohesion);
  shear.emplace_back("friction_angle", s.shear.friction_angle);
  shear.emplace_back("shear_deformation_modulus", s.shear.shear_deformation_modulus);
  o.emplace_back("shear", std::move(shear));
  if (s.reece) {
    auto r = json::object();
    r.emplace_back("n", s.reece->n);
    if (s.reece->k_1) r.emplace_back("k_1", *s.reece->k_1);
    if (s.reece->k_2) r.emplace_back("k_2", *s.reece->k_2);
    if (s.reece->k_c_prime) r.emplace_back("k_c_prime", *s.reece->k_c_prime);
    if (s.reece->k_phi_prime) r.emplace_back("k_phi_prime", *s.reece->k_phi_prime);
    o.emplace_back("reece", std::move(r));
  }
  if (s.wong_reece) {
    auto w = json::object();
    w.emplace_back("c1", s.wong_reece->c1);
    w.emplace_back("c2", s.wong_reece->c2);
    w.emplace_back("rebound", s.wong_reece->rebound);
    o.emplace_back("wong_reece", std::move(w));
  }
  o.emplace_back("notes", s.notes);
  return json::Value(std::move(o));
}

json::Value optional_json(const std::optional<double>& v) {
  if (v) return *v;
  return nullptr;
}

json::Value grousers_json(const Grousers& g) {
  return json::Object{{"count", g.count}, {"height", g.height}};
}

json::Value vehicle_json(const Vehicle& v) {
  auto o = json::object();
  o.emplace_back("id", v.id);
  o.emplace_back("name", v.name);
  o.emplace_back("source", v.source);
  o.emplace_back("body", v.body);
  o.emplace_back("gravity", v.gravity);
  o.emplace_back("mass", v.mass);
  o.emplace_back("locomotion", v.locomotion == Locomotion::wheeled   ? "wheeled"
                               : v.locomotion == Locomotion::tracked ? "tracked"
                                                                     : "legged");
  if (v.wheels) {
    o.emplace_back("wheels", json::Object{{"count", v.wheels->count},
                                          {"diameter", v.wheels->diameter},
                                          {"width", v.wheels->width},
                                          {"driven", v.wheels->driven},
                                          {"per_rut", v.wheels->per_rut},
                                          {"grousers", grousers_json(v.wheels->grousers)}});
  }
  if (v.tracks) {
    o.emplace_back("tracks", json::Object{{"count", v.tracks->count},
                                          {"contact_length", v.tracks->contact_length},
                                          {"width", v.tracks->width},
                                          {"grousers", grousers_json(v.tracks->grousers)}});
  }
  if (v.legs) {
    o.emplace_back("legs", json::Object{{"count", v.legs->count},
                                        {"in_stance", v.legs->in_stance},
                                        {"foot_diameter", optional_json(v.legs->foot_diameter)},
                                        {"foot_length", optional_json(v.legs->foot_length)},
                                        {"foot_width", optional_json(v.legs->foot_width)},
                                        {"stride", v.legs->stride}});
  }
  const VehicleGeometry& g = v.geometry;
  o.emplace_back("geometry", json::Object{{"wheelbase", optional_json(g.wheelbase)},
                                          {"track_width", optional_json(g.track_width)},
                                          {"cg_height", optional_json(g.cg_height)},
                                          {"ground_clearance", optional_json(g.ground_clearance)},
                                          {"length", optional_json(g.length)},
                                          {"width", optional_json(g.width)}});
  o.emplace_back("notes", v.notes);
  return json::Value(std::move(o));
}

// Gravity [m/s^2] of a body's name; numbers come through the broadcast arrays.
double gravity_of_name(const std::string& body) {
  return body_gravity(body);
}

// ---- Broadcasting ----------------------------------------------------------------------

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

Broadcast broadcast(const std::vector<std::pair<const char*, py::object>>& args) {
  py::module_ np = py::module_::import("numpy");
  py::list arrays;
  for (const auto& [name, value] : args) {
    py::object a;
    try {
      a = np.attr("asarray")(value, py::arg("dtype") = np.attr("float64"));
    } catch (py::error_already_set& e) {
      throw InputError(std::string(name) + ": must be a number or an array of numbers");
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
  [[nodiscard]] py::dict to_dict() const {
    py::dict d;
    for (std::size_t k = 0; k < keys.size(); ++k)
      d[py::str(keys[k])] = arrays[k];
    d["valid"] = valid;
    d["immobilised"] = immobilised;
    return d;
  }
};

// Range checks as the CLI's options make them (cli/common.cpp option_in_range), by argument.
std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return round_trip_number(v);
}

// A word option, checked as the CLI's validators check it (CLI::IsMember).
std::string word_in(const char* name, const std::string& word,
                    const std::vector<std::string>& allowed) {
  for (const auto& a : allowed) {
    if (word == a) return word;
  }
  std::string list;
  for (const auto& a : allowed)
    list += (list.empty() ? "" : ", ") + a;
  throw InputError(std::string(name) + ": must be one of " + list + ", got \"" + word + "\"");
}

// `model` of a report: the CLI's --model check (cli/common.cpp add_model_option).
std::string report_model(const std::string& v) {
  if (v == "bekker" || v == "wong-reece") return v;
  if (v.starts_with("test-data:") && v.size() > 10) return v;
  throw InputError("model: must be bekker, wong-reece or test-data:FILE.csv, got \"" + v + "\"");
}

void check_positive(const char* name, double v, double max, double minimum, const char* unit) {
  if (!(v > 0.0 && v <= max)) {
    throw InputError(std::string(name) + ": must be in (0, " + cli::sig(max) + "] " + unit +
                     ", got " + number_text(v));
  }
  if (v < minimum) {
    throw InputError(std::string(name) + ": must be at least " + cli::sig(minimum) + " " + unit +
                     " to be physical, got " + number_text(v));
  }
}

Grousers grousers_of(double count, double height) {
  Grousers g;
  if (count == 0.0) return g;  // no grousers: the height is ignored
  if (!(count >= 1.0 && count <= 1000.0) || count != std::floor(count)) {
    throw InputError("grousers: must be 0 (none) or a whole number from 1 to 1000, got " +
                     number_text(count));
  }
  g.count = static_cast<int>(count);
  check_positive("grouser_height", height, 10.0, 1e-4, "m");
  g.height = height;
  return g;
}

void check_slip(double slip, bool braked) {
  const double low = braked ? -1.0 : 0.0;
  if (!(slip >= low && slip <= 1.0)) {
    throw InputError(braked
                         ? "slip: must be in [-1, 1] (negative: braked), got " + number_text(slip)
                         : "slip: must be in [0, 1] (driven; braked wheels need model "
                           "\"wong-reece\"), got " +
                               number_text(slip));
  }
}

void check_gravity(double g) {
  if (!(g > 0.0 && g <= 100.0)) {
    throw InputError("gravity: must be in (0, 100] m/s^2, got " + number_text(g));
  }
  if (g < 1e-3) {
    throw InputError("gravity: must be at least 0.001 m/s^2 to be physical, got " + number_text(g));
  }
}

// `gravity`: a body's name or a number (or an array) [m/s^2].
py::object gravity_argument(const py::object& gravity) {
  if (py::isinstance<py::str>(gravity)) {
    return py::float_(gravity_of_name(gravity.cast<std::string>()));
  }
  return gravity;
}

const std::vector<std::string> kBekkerWheelKeys{"sinkage",
                                                "entry_angle",
                                                "contact_length",
                                                "compaction_resistance",
                                                "bulldozing_resistance",
                                                "max_soil_thrust",
                                                "soil_thrust",
                                                "drawbar_pull",
                                                "torque"};
const std::vector<std::string> kWongReeceWheelKeys{"sinkage",
                                                   "entry_angle",
                                                   "max_stress_angle",
                                                   "exit_angle",
                                                   "contact_length",
                                                   "compaction_resistance",
                                                   "bulldozing_resistance",
                                                   "soil_thrust",
                                                   "max_soil_thrust",
                                                   "drawbar_pull",
                                                   "torque",
                                                   "tractive_efficiency",
                                                   "vertical_force_residual"};
const std::vector<std::string> kTrackKeys{
    "ground_pressure",       "sinkage",         "contact_length", "compaction_resistance",
    "bulldozing_resistance", "max_soil_thrust", "soil_thrust",    "drawbar_pull"};

py::dict wheel(const py::object& soil_arg, const py::object& diameter, const py::object& width,
               const py::object& load, const py::object& slip, const py::object& gravity,
               const std::string& model_word, const py::object& grousers,
               const py::object& grouser_height, const std::string& bulldozing_word, double n_slip,
               const std::optional<std::string>& soil_dir) {
  const Soil soil = resolve_soil(soil_arg, soil_dir);
  if (model_word != "bekker" && model_word != "wong-reece") {
    throw InputError("model: must be \"bekker\" or \"wong-reece\", got \"" + model_word + "\"");
  }
  const bool wong_reece = model_word == "wong-reece";
  const BulldozingOnset onset = cli::parse_bulldozing(
      word_in("bulldozing", bulldozing_word, {"onset", "threshold", "none", "full"}));
  if (!(n_slip >= -1.0 && n_slip <= 2.0)) {
    throw InputError("n_slip: must be in [-1, 2], got " + number_text(n_slip));
  }
  const Broadcast b = broadcast({{"diameter", diameter},
                                 {"width", width},
                                 {"load", load},
                                 {"slip", slip},
                                 {"gravity", gravity_argument(gravity)},
                                 {"grousers", grousers},
                                 {"grouser_height", grouser_height}});
  Outputs out(b.shape, wong_reece ? kWongReeceWheelKeys : kBekkerWheelKeys);
  {
    py::gil_scoped_release release;
    Cursor c(b);
    double g_model = kNaN;
    SoilModel model;
    std::optional<WongReeceSoil> wr;
    for (py::ssize_t e = 0; e < b.size; ++e, c.next()) {
      RigidWheel w;
      w.diameter = c[0];
      w.width = c[1];
      const double w_load = c[2];
      const double i = c[3];
      const double g = c[4];
      check_positive("diameter", w.diameter, 100.0, 1e-4, "m");
      check_positive("width", w.width, 100.0, 1e-4, "m");
      check_positive("load", w_load, 1e9, 1e-3, "N");
      check_slip(i, wong_reece);
      w.grousers = grousers_of(c[5], c[6]);
      if (!(g == g_model)) {
        check_gravity(g);
        model = make_soil_model(soil, g);
        if (wong_reece) wr = make_wong_reece_soil(soil, g, n_slip);
        g_model = g;
      }
      if (wong_reece) {
        const WongReeceResult r =
            evaluate_wong_reece_wheel(*wr, w.diameter, w.width, w.grousers, w_load, i);
        const double radius = 0.5 * w.diameter + w.grousers.height;
        const auto& f = r.forces;
        const double v[] = {r.sinkage,
                            r.angles.theta_1,
                            r.angles.theta_m,
                            r.angles.theta_2,
                            radius * (std::sin(r.angles.theta_1) - std::sin(r.angles.theta_2)),
                            f.resistance,
                            kNaN,
                            f.thrust,
                            kNaN,
                            f.drawbar_pull,
                            f.torque,
                            r.tractive_efficiency.value_or(kNaN),
                            r.vertical_force_residual};
        for (std::size_t k = 0; k < out.data.size(); ++k)
          out.data[k][e] = r.immobilised ? kNaN : v[k];
        out.immobilised_data[e] = r.immobilised;
        out.valid_data[e] = !r.immobilised && !r.large_sinkage;
      } else {
        const BekkerWheelResult r = evaluate_bekker_wheel(model, w, w_load, i, true, onset);
        const double v[] = {r.sinkage,
                            r.entry_angle,
                            r.contact_length,
                            r.compaction_resistance,
                            r.bulldozing_resistance,
                            r.max_soil_thrust,
                            r.soil_thrust,
                            r.drawbar_pull,
                            r.soil_thrust * 0.5 * w.diameter};
        for (std::size_t k = 0; k < out.data.size(); ++k)
          out.data[k][e] = r.immobilised ? kNaN : v[k];
        out.immobilised_data[e] = r.immobilised;
        out.valid_data[e] = r.valid();
      }
    }
  }
  return out.to_dict();
}

py::dict track(const py::object& soil_arg, const py::object& length, const py::object& width,
               const py::object& load, const py::object& slip, const py::object& gravity,
               const py::object& grousers, const py::object& grouser_height,
               const std::optional<std::string>& soil_dir) {
  const Soil soil = resolve_soil(soil_arg, soil_dir);
  const Broadcast b = broadcast({{"length", length},
                                 {"width", width},
                                 {"load", load},
                                 {"slip", slip},
                                 {"gravity", gravity_argument(gravity)},
                                 {"grousers", grousers},
                                 {"grouser_height", grouser_height}});
  Outputs out(b.shape, kTrackKeys);
  {
    py::gil_scoped_release release;
    Cursor c(b);
    double g_model = kNaN;
    SoilModel model;
    for (py::ssize_t e = 0; e < b.size; ++e, c.next()) {
      Track t;
      t.contact_length = c[0];
      t.width = c[1];
      const double t_load = c[2];
      const double i = c[3];
      const double g = c[4];
      check_positive("length", t.contact_length, 100.0, 1e-4, "m");
      check_positive("width", t.width, 100.0, 1e-4, "m");
      check_positive("load", t_load, 1e9, 1e-3, "N");
      check_slip(i, false);
      t.grousers = grousers_of(c[5], c[6]);
      if (!(g == g_model)) {
        check_gravity(g);
        model = make_soil_model(soil, g);
        g_model = g;
      }
      const TrackResult r = evaluate_track(model, t, t_load, i);
      const double v[] = {
          r.ground_pressure,       r.sinkage,         r.contact_length, r.compaction_resistance,
          r.bulldozing_resistance, r.max_soil_thrust, r.soil_thrust,    r.drawbar_pull};
      for (std::size_t k = 0; k < out.data.size(); ++k)
        out.data[k][e] = v[k];
      out.immobilised_data[e] = false;
      out.valid_data[e] = !r.large_sinkage;
    }
  }
  return out.to_dict();
}

// ---- Report ----------------------------------------------------------------------------

// A number option as the CLI's text: round_trip_number reads back as the same double.
std::string option_text(const py::object& v, const char* unit = "") {
  if (v.is_none()) return "";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  double x = 0.0;
  try {
    x = v.cast<double>();
  } catch (const py::cast_error&) {
    throw InputError("a report option must be a number or a string, got a " +
                     py::str(py::type::of(v).attr("__name__")).cast<std::string>());
  }
  return round_trip_number(x) + unit;
}

struct ReportArguments {
  cli::ReportOptions options;
  Vehicle vehicle;
  std::vector<Soil> soils;
  std::vector<double> slopes;
};

ReportArguments report_arguments(const py::object& vehicle, const py::object& soil,
                                 const py::object& slope, const py::kwargs& kwargs) {
  ReportArguments a;
  cli::ReportOptions& o = a.options;
  std::optional<std::string> vehicle_dir, soil_dir;
  for (const auto& [key_handle, value_handle] : kwargs) {
    const std::string key = py::str(key_handle).cast<std::string>();
    const py::object value = py::reinterpret_borrow<py::object>(value_handle);
    if (value.is_none()) continue;
    if (key == "vehicle_dir") {
      vehicle_dir = py::str(value).cast<std::string>();
    } else if (key == "soil_dir") {
      soil_dir = py::str(value).cast<std::string>();
    } else if (key == "slip_limit") {
      o.slip_limit = option_text(value);
    } else if (key == "model") {
      o.model = report_model(value.cast<std::string>());
    } else if (key == "equilibrium") {
      o.equilibrium = word_in("equilibrium", value.cast<std::string>(), {"common", "local"});
    } else if (key == "multipass") {
      o.no_multipass = !value.cast<bool>();
    } else if (key == "speed") {
      o.speed = option_text(value);
    } else if (key == "efficiency") {
      o.efficiency = option_text(value);
    } else if (key == "mass") {
      o.mass = option_text(value);
    } else if (key == "gravity") {
      if (py::isinstance<py::str>(value)) {
        o.body = word_in("gravity", value.cast<std::string>(), {"earth", "mars", "moon"});
      } else {
        o.gravity = option_text(value);
      }
    } else if (key == "slip") {
      o.slip = option_text(value);
    } else if (key == "other_resistance") {
      o.other_resistance = option_text(value);
    } else if (key == "bulldozing") {
      o.bulldozing =
          word_in("bulldozing", value.cast<std::string>(), {"onset", "threshold", "none", "full"});
    } else if (key == "rocks") {
      o.rocks = value.cast<std::string>();
    } else {
      throw InputError("report: unknown option \"" + key +
                       "\"; known: slip_limit, model, equilibrium, multipass, speed, efficiency, "
                       "mass, gravity, slip, other_resistance, bulldozing, rocks, vehicle_dir, "
                       "soil_dir");
    }
  }
  a.vehicle = resolve_vehicle(vehicle, vehicle_dir);
  if (py::isinstance<py::list>(soil) || py::isinstance<py::tuple>(soil)) {
    for (const auto& s : soil)
      a.soils.push_back(resolve_soil(s, soil_dir));
  } else {
    a.soils.push_back(resolve_soil(soil, soil_dir));
  }
  if (a.soils.empty()) throw InputError("soil: give at least one soil");
  constexpr double kDeg = std::numbers::pi / 180.0;
  auto add_slope = [&a](const py::handle& s) {
    double x = 0.0;
    try {
      x = s.cast<double>();
    } catch (const py::cast_error&) {
      throw InputError("slope: must be a number or a list of numbers [rad]");
    }
    if (!(x >= 0.0 && x <= 80.0 * kDeg)) {
      throw InputError("slope: must be in [0, 1.396] rad (0 to 80 deg, uphill), got " +
                       number_text(x));
    }
    a.slopes.push_back(x);
  };
  if (py::isinstance<py::float_>(slope) || py::isinstance<py::int_>(slope)) {
    add_slope(slope);
  } else {
    for (const auto& s : py::iter(py::module_::import("numpy").attr("ravel")(slope)))
      add_slope(s);
  }
  if (a.slopes.empty()) throw InputError("slope: give at least one slope");
  return a;
}

ReportRequest report_request(ReportArguments a) {
  ReportRequest r = cli::make_report_request(a.options, std::move(a.vehicle), std::move(a.soils));
  r.slopes = a.slopes;
  return r;
}

py::object report(const py::object& vehicle, const py::object& soil, const py::object& slope,
                  const py::kwargs& kwargs) {
  ReportRequest request = report_request(report_arguments(vehicle, soil, slope, kwargs));
  json::Value j;
  {
    py::gil_scoped_release release;
    j = report_json(build_report(request));
  }
  return to_python(j);
}

// The median time [s] of `repeat` evaluations of the report in C++ alone (build_report and
// report_json), for the benchmark of the Python call's overhead.
double report_evaluation_seconds(const py::object& vehicle, const py::object& soil,
                                 const py::object& slope, int repeat, const py::kwargs& kwargs) {
  const ReportRequest request = report_request(report_arguments(vehicle, soil, slope, kwargs));
  std::vector<double> t;
  py::gil_scoped_release release;
  for (int k = 0; k < repeat; ++k) {
    const auto start = std::chrono::steady_clock::now();
    const json::Value j = report_json(build_report(request));
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t.empty() ? kNaN : t[t.size() / 2];
}

// The text the CLI's command `run` prints on std::cout, captured in memory (no file is
// written); std::cout is restored whatever happens.
template <class Run>
std::string printed_by(Run&& run) {
  std::ostringstream text;
  std::streambuf* const saved = std::cout.rdbuf(text.rdbuf());
  try {
    run();
  } catch (...) {
    std::cout.rdbuf(saved);
    throw;
  }
  std::cout.rdbuf(saved);
  return text.str();
}

// `terramech mfp --format json`, run by the CLI's own command with its output in memory.
py::object mfp(const py::object& vehicle, const py::kwargs& kwargs) {
  cli::MfpOptions o;
  if (!vehicle.is_none()) {
    if (py::isinstance<PyVehicle>(vehicle)) {
      throw InputError("mfp: give the vehicle's id or path (a loaded Vehicle has no file here)");
    }
    o.vehicle = py::str(py::module_::import("os").attr("fspath")(vehicle)).cast<std::string>();
  }
  for (const auto& [key_handle, value_handle] : kwargs) {
    const std::string key = py::str(key_handle).cast<std::string>();
    const py::object value = py::reinterpret_borrow<py::object>(value_handle);
    if (value.is_none()) continue;
    if (key == "vehicle_dir") {
      o.vehicle_dir = py::str(value).cast<std::string>();
    } else if (key == "diagonal") {
      o.diagonal = option_text(value);
    } else if (key == "length") {
      o.length = option_text(value);
    } else if (key == "max_rock_height") {
      o.max_rock_height = option_text(value);
    } else if (key == "min_diameter") {
      o.min_diameter = option_text(value);
    } else if (key == "rocks") {
      o.rocks = value.cast<std::string>();
    } else if (key == "heights") {
      o.heights = word_in("heights", value.cast<std::string>(), {"vl1", "vl2"});
    } else if (key == "mode") {
      o.mode = word_in("mode", value.cast<std::string>(), {"physical", "seed"});
    } else if (key == "friction") {
      o.friction = option_text(value);
    } else if (key == "area") {
      o.area = option_text(value);
    } else if (key == "table") {
      o.table = value.cast<bool>();
    } else {
      throw InputError("mfp: unknown option \"" + key +
                       "\"; known: diagonal, length, max_rock_height, min_diameter, rocks, "
                       "heights, mode, friction, area, table, vehicle_dir");
    }
  }
  o.format = "json";
  o.output.clear();
  return to_python(json::Value::parse(printed_by([&] { (void)cli::run_mfp(o); })));
}

// `terramech synth STUDY --format json`: the study solved as run_synth solves it (its file
// loaded with the same vehicle and soil lookup), its JSON report as Python objects.
py::object synth(const py::object& study_arg, const std::optional<std::string>& vehicle_dir_arg,
                 const std::optional<std::string>& soil_dir_arg) {
  const std::string vehicle_dir = dir_or_empty(vehicle_dir_arg);
  const std::string soil_dir = dir_or_empty(soil_dir_arg);
  const auto find_vehicle = [&](const std::string& spec) {
    const Vehicle v = cli::find_vehicle(spec, vehicle_dir);
    const bool is_path = spec.find('/') != std::string::npos ||
                         (spec.size() > 5 && spec.substr(spec.size() - 5) == ".yaml");
    const std::filesystem::path file = is_path
                                           ? std::filesystem::path(spec)
                                           : cli::vehicle_directory(vehicle_dir) / (spec + ".yaml");
    return std::make_pair(v, file);
  };
  const auto find_soil = [&](const std::string& spec) { return cli::find_soil(spec, soil_dir); };
  Study study;
  if (py::isinstance<py::dict>(study_arg)) {
    // YAML reads JSON: the dict is read as one JSON document, in memory.
    study = load_study_text(json::dump(from_python(study_arg)), "study (dict)", find_vehicle,
                            find_soil);
  } else {
    const std::string path =
        py::str(py::module_::import("os").attr("fspath")(study_arg)).cast<std::string>();
    if (!std::filesystem::is_regular_file(path)) {
      throw InputError("study: no study file \"" + path + "\"");
    }
    study = load_study_file(path, find_vehicle, find_soil);
  }
  std::ostringstream out;
  {
    py::gil_scoped_release release;
    SynthesisReport report;
    report.study = &study;
    report.result = solve_study(study, true);
    write_synthesis_report(out, report, "json");
  }
  return to_python(json::Value::parse(out.str()));
}

// `terramech compare --format json`, run by the CLI's own command with its output in memory.
py::object compare(const py::object& soil, const py::object& data, const std::string& model,
                   const std::optional<std::string>& bulldozing,
                   const std::optional<std::string>& soil_dir) {
  cli::CompareOptions o;
  o.soil.soil = soil_spec(soil);
  o.soil.soil_dir = dir_or_empty(soil_dir);
  o.data = py::str(py::module_::import("os").attr("fspath")(data)).cast<std::string>();
  o.model = word_in("model", model, {"all", "bekker", "wong-reece"});
  if (bulldozing) {
    o.bulldozing = word_in("bulldozing", *bulldozing, {"onset", "threshold", "none", "full"});
  }
  o.format = "json";
  o.output.clear();
  return to_python(json::Value::parse(printed_by([&] { (void)cli::run_compare(o); })));
}

}  // namespace

PYBIND11_MODULE(_terramech, m) {
  m.doc() = "terramech: vehicle-terrain mechanics (Bekker-Wong), SI units and radians";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<PySoil>(m, "Soil", "A soil of the library (SI units, radians)")
      .def_property_readonly("id", [](const PySoil& s) { return s.soil.id; })
      .def_property_readonly("name", [](const PySoil& s) { return s.soil.name; })
      .def_property_readonly("source", [](const PySoil& s) { return s.soil.source; })
      .def_property_readonly(
          "density", [](const PySoil& s) { return s.soil.density; }, "bulk density rho [kg/m^3]")
      .def_property_readonly(
          "n", [](const PySoil& s) { return s.soil.bekker.n; }, "sinkage exponent n [-]")
      .def_property_readonly(
          "k_c", [](const PySoil& s) { return s.soil.bekker.k_c; },
          "cohesive modulus k_c [N/m^(n+1)]")
      .def_property_readonly(
          "k_phi", [](const PySoil& s) { return s.soil.bekker.k_phi; },
          "frictional modulus k_phi [N/m^(n+2)]")
      .def_property_readonly(
          "cohesion", [](const PySoil& s) { return s.soil.shear.cohesion; }, "cohesion c [Pa]")
      .def_property_readonly(
          "friction_angle", [](const PySoil& s) { return s.soil.shear.friction_angle; },
          "internal friction angle phi [rad]")
      .def_property_readonly(
          "shear_deformation_modulus",
          [](const PySoil& s) { return s.soil.shear.shear_deformation_modulus; },
          "shear deformation modulus K [m]")
      .def(
          "to_dict", [](const PySoil& s) { return to_python(soil_json(s.soil)); },
          "The soil's parameters as a dict (SI units, radians)")
      .def("__repr__", [](const PySoil& s) { return "<terramech.Soil " + s.soil.id + ">"; });

  py::class_<PyVehicle>(m, "Vehicle", "A vehicle of the library (SI units)")
      .def_property_readonly("id", [](const PyVehicle& v) { return v.vehicle.id; })
      .def_property_readonly("name", [](const PyVehicle& v) { return v.vehicle.name; })
      .def_property_readonly("source", [](const PyVehicle& v) { return v.vehicle.source; })
      .def_property_readonly("body", [](const PyVehicle& v) { return v.vehicle.body; })
      .def_property_readonly(
          "gravity", [](const PyVehicle& v) { return v.vehicle.gravity; }, "gravity g [m/s^2]")
      .def_property_readonly(
          "mass", [](const PyVehicle& v) { return v.vehicle.mass; }, "mass m [kg]")
      .def_property_readonly(
          "locomotion",
          [](const PyVehicle& v) {
            return to_python(vehicle_json(v.vehicle)["locomotion"]).cast<std::string>();
          })
      .def(
          "to_dict", [](const PyVehicle& v) { return to_python(vehicle_json(v.vehicle)); },
          "The vehicle's parameters as a dict (SI units)")
      .def("__repr__",
           [](const PyVehicle& v) { return "<terramech.Vehicle " + v.vehicle.id + ">"; });

  m.def(
      "load_soil",
      [](const py::object& spec, const std::optional<std::string>& soil_dir) {
        return PySoil{cli::find_soil(soil_spec(spec), dir_or_empty(soil_dir))};
      },
      py::arg("id_or_path"), py::arg("soil_dir") = py::none(),
      "Loads a soil by id (in soil_dir, $TERRAMECH_SOIL_DIR or the project's soils/) or path");
  m.def(
      "load_vehicle",
      [](const py::object& spec, const std::optional<std::string>& vehicle_dir) {
        return PyVehicle{resolve_vehicle(spec, vehicle_dir)};
      },
      py::arg("id_or_path"), py::arg("vehicle_dir") = py::none(),
      "Loads a vehicle by id (in vehicle_dir, $TERRAMECH_VEHICLE_DIR or the project's "
      "vehicles/) or path");
  m.def("wheel", &wheel, py::arg("soil"), py::arg("diameter"), py::arg("width"), py::arg("load"),
        py::arg("slip") = 0.0, py::arg("gravity") = py::str("earth"),
        py::arg("model") =
            std::string(kDefaultWheelModel == WheelModel::bekker ? "bekker" : "wong-reece"),
        py::arg("grousers") = 0, py::arg("grouser_height") = 0.0,
        py::arg("bulldozing") = std::string("onset"), py::arg("n_slip") = 0.0,
        py::arg("soil_dir") = py::none(),
        "Rigid wheel: diameter [m], width [m], load [N], slip [-], gravity (a body or [m/s^2]); "
        "arrays broadcast; a dict of arrays with the keys of `terramech wheel --format json`");
  m.def("track", &track, py::arg("soil"), py::arg("length"), py::arg("width"), py::arg("load"),
        py::arg("slip") = 0.0, py::arg("gravity") = py::str("earth"), py::arg("grousers") = 0,
        py::arg("grouser_height") = 0.0, py::arg("soil_dir") = py::none(),
        "Bekker track: contact length [m], width [m], load [N], slip [-]; arrays broadcast; a "
        "dict of arrays with the keys of `terramech track --format json`");
  m.def("report", &report, py::arg("vehicle"), py::arg("soil"), py::arg("slope") = 0.0,
        "The report of `terramech report --format json` as Python objects; slope [rad]");
  m.def("_report_evaluation_seconds", &report_evaluation_seconds, py::arg("vehicle"),
        py::arg("soil"), py::arg("slope") = 0.0, py::arg("repeat") = 100,
        "Median time [s] of the report's C++ evaluation alone (for the benchmark)");
  m.def("synth", &synth, py::arg("study"), py::arg("vehicle_dir") = py::none(),
        py::arg("soil_dir") = py::none(),
        "A design study (a file's path, or a dict as the file's YAML reads) solved, as "
        "`terramech synth STUDY --format json` gives it");
  m.def("compare", &compare, py::arg("soil"), py::arg("data"), py::arg("model") = "all",
        py::arg("bulldozing") = py::none(), py::arg("soil_dir") = py::none(),
        "The wheel models against measured wheel tests (a CSV), as `terramech compare "
        "--format json` gives it; soil an id or a path");
  m.def("mfp", &mfp, py::arg("vehicle") = py::none(),
        "The mean free path of `terramech mfp --format json` as Python objects; lengths [m]");
}
