#include "reports.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "convert.hpp"
#include "fields.hpp"
#include "objects.hpp"
#include "terramech/app/inputs.hpp"
#include "terramech/app/report.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/report/report.hpp"
#include "terramech/synthesis/study.hpp"
#include "terramech/synthesis/synthesis.hpp"
#include "terramech/synthesis/synthesis_report.hpp"
#include "terramech/units/angle.hpp"

namespace terramech::python {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct ReportArguments {
  app::ReportInputs options;
  Vehicle vehicle;
  std::vector<Soil> soils;
  std::vector<double> slopes;
};

// The inputs of report from its keywords, through the library's table of report's inputs
// (app::fields(ReportInputs), the CLI's options) but for what Python gives otherwise: the
// vehicle, soils and slopes as arguments (objects, ids or paths; slopes in radians),
// `multipass` as one bool (the CLI's --multipass and --no-multipass), and `gravity` as a body's
// name or an acceleration (the CLI's --body or --gravity).
ReportArguments report_arguments(const py::object& vehicle, const py::object& soil,
                                 const py::object& slope, const py::kwargs& kwargs) {
  ReportArguments a;
  app::ReportInputs& o = a.options;
  py::kwargs rest;
  for (const auto& [key_handle, value_handle] : kwargs) {
    const std::string key = py::str(key_handle).cast<std::string>();
    const py::object value = py::reinterpret_borrow<py::object>(value_handle);
    if (key == "multipass") {
      if (value.is_none()) continue;
      if (!py::isinstance<py::bool_>(value)) {
        throw InputError("multipass: must be True or False, got " + type_name(value));
      }
      o.no_multipass = !value.cast<bool>();
      o.multipass = value.cast<bool>();
    } else if (key == "gravity" && py::isinstance<py::str>(value)) {
      o.body = word_argument("gravity", value, {"earth", "mars", "moon"});
    } else {
      rest[key_handle] = value;
    }
  }
  const app::Fields fields = app::fields(o);
  const std::vector<std::string_view> taken{"soil", "slope", "no_multipass", "body"};
  set_fields("report", fields, rest, taken);
  // The table's rules over the fields a keyword sets (the vehicle, soils and slopes are checked
  // as they are resolved below).
  app::Fields keywords;
  for (const app::Field& f : fields) {
    if (std::isupper(static_cast<unsigned char>(f.name.front())) ||
        std::find(taken.begin(), taken.end(), f.name) != taken.end()) {
      continue;
    }
    keywords.push_back(f);
  }
  app::check(keywords);
  app::check_model_word(o.model);
  const std::string vehicle_dir = o.vehicle_dir;
  const std::string soil_dir = o.soil_dir;
  a.vehicle = resolve_vehicle(vehicle, vehicle_dir);
  if (py::isinstance<py::list>(soil) || py::isinstance<py::tuple>(soil)) {
    for (const auto& s : soil)
      a.soils.push_back(resolve_soil(s, soil_dir));
  } else {
    a.soils.push_back(resolve_soil(soil, soil_dir));
  }
  if (a.soils.empty()) throw InputError("soil: give at least one soil");
  auto add_slope = [&a](const py::handle& s) {
    if (py::isinstance<py::bool_>(s) ||
        py::isinstance(s, py::module_::import("numpy").attr("bool_"))) {
      throw InputError("slope: must be a number or a list of numbers [rad], got a bool");
    }
    double x = 0.0;
    try {
      x = s.cast<double>();
    } catch (const py::cast_error&) {
      throw InputError("slope: must be a number or a list of numbers [rad]");
    }
    if (!(x >= 0.0 && x <= 80.0 * units::kRadiansPerDegree)) {
      throw InputError("slope: must be in [0, 1.396] rad (0 to 80 deg, uphill), got " +
                       number_text(x));
    }
    a.slopes.push_back(x);
  };
  if (py::isinstance<py::float_>(slope) || py::isinstance<py::int_>(slope)) {
    add_slope(slope);
  } else {
    // A number or a 1-D list or array: a table of slopes is not read row by row.
    check_sequence("slope", slope);
    py::object given;
    try {
      given = py::module_::import("numpy").attr("asarray")(slope);
    } catch (const py::error_already_set&) {  // a ragged list, a cycle
      throw InputError("slope: must be a number or a list of numbers [rad], got " +
                       type_name(slope));
    }
    const auto ndim = given.attr("ndim").cast<py::ssize_t>();
    if (ndim > 1) {
      throw InputError("slope: must be a number or a 1-D list of numbers [rad], got the shape " +
                       py::str(given.attr("shape")).cast<std::string>());
    }
    for (const auto& s : py::iter(given.attr("ravel")()))
      add_slope(s);
  }
  if (a.slopes.empty()) throw InputError("slope: give at least one slope");
  return a;
}

ReportRequest report_request(ReportArguments a) {
  ReportRequest r = app::make_report_request(a.options, std::move(a.vehicle), std::move(a.soils));
  r.slopes = a.slopes;
  return r;
}

}  // namespace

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

py::object synth(const py::object& study_arg, const py::object& vehicle_dir_arg,
                 const py::object& soil_dir_arg) {
  const std::string vehicle_dir = directory_argument("vehicle_dir", vehicle_dir_arg);
  const std::string soil_dir = directory_argument("soil_dir", soil_dir_arg);
  // A relative path in a study file is taken from the study's folder, in a dict from the
  // working directory (the catalog, as the CLI's synth).
  std::filesystem::path study_dir;
  const auto find_vehicle = [&](const std::string& spec) {
    const std::filesystem::path file = app::find_vehicle_path(spec, vehicle_dir, study_dir);
    const Vehicle v = with_warnings([&] { return app::load_vehicle_reporting(file); });
    return std::make_pair(v, file);
  };
  const auto find_soil = [&](const std::string& spec) {
    return app::find_soil(spec, soil_dir, study_dir);
  };
  Study study;
  if (py::isinstance<py::dict>(study_arg)) {
    // YAML reads JSON: the dict is read as one JSON document, in memory.
    study = load_study_text(json::dump(from_python(study_arg, "study")), "study (dict)",
                            find_vehicle, find_soil);
  } else {
    const std::string path = path_argument("study", study_arg);
    std::error_code error;  // a name too long is no study file either
    if (!std::filesystem::is_regular_file(path, error)) {
      throw InputError("study: no study file \"" + path + "\"");
    }
    study_dir = std::filesystem::absolute(path).parent_path();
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

}  // namespace terramech::python
