#pragma once
// terramech.report and terramech.synth: the CLI's performance report and design study, built
// by the same library calls, as Python objects.

#include <pybind11/pybind11.h>

namespace terramech::python {

namespace py = pybind11;

/// The report of `terramech report VEHICLE --soil S... --format json` for `vehicle` (a Vehicle,
/// an id or a path) on `soil` (one or a list) at `slope` [rad] (a number or an array), with the
/// report's options as keyword arguments (slip_limit, model, speed [m/s], mass [kg], ...).
/// @throws InputError for a bad argument, naming it
[[nodiscard]] py::object report(const py::object& vehicle, const py::object& soil,
                                const py::object& slope, const py::kwargs& options);

/// The median wall time [s] of `repeat` evaluations of that report in C++ alone (the report
/// and its JSON), for the benchmark of the Python call's overhead.
[[nodiscard]] double report_evaluation_seconds(const py::object& vehicle, const py::object& soil,
                                               const py::object& slope, int repeat,
                                               const py::kwargs& options);

/// The design study at a path, or given as a dict that reads as its YAML, solved as
/// `terramech synth STUDY --format json` solves it; its report as Python objects.
/// @throws InputError for a bad study
[[nodiscard]] py::object synth(const py::object& study, const py::object& vehicle_dir,
                               const py::object& soil_dir);

}  // namespace terramech::python
