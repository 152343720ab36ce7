// The `terramech` Python module (docs/python.md): the bindings of the soil and vehicle
// loaders, the calculators over NumPy arrays (calculators.cpp), the report and study
// (reports.cpp) and the CLI's other commands (commands.cpp). Every figure comes from the same
// library calls as the CLI's, so that Python and `terramech ... --format json` give the same
// bits.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "calculators.hpp"
#include "commands.hpp"
#include "convert.hpp"
#include "objects.hpp"
#include "reports.hpp"
#include "terramech/app/campaign.hpp"
#include "terramech/app/face.hpp"
#include "terramech/app/inputs.hpp"
#include "terramech/error.hpp"
#include "terramech/io/message.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil_json.hpp"
#include "terramech/soil/soil_schema.hpp"
#include "terramech/vehicle/vehicle_json.hpp"
#include "terramech/version.hpp"

namespace py = pybind11;
using namespace terramech;
using namespace terramech::python;

PYBIND11_MODULE(_terramech, m) {
  terramech::app::set_face(terramech::app::Face::python);
  m.attr("__version__") = terramech::kVersion;
  m.doc() = "terramech: vehicle-terrain mechanics (Bekker-Wong), SI units and radians";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, terramech::app::in_face_words(one_line(e.what())).c_str());
    }
  });

  py::class_<PySoil> soil(m, "Soil", "A soil of the library (SI units, radians)");
  soil.def(py::init(&make_soil), py::arg("definition"),
           "A soil from a dict in the form of a soil file (values with their units: "
           "{'id': 'my-sand', 'bekker': {'n': 1.1, 'k_c': '0.9 kN/m^(n+1)', ...}, ...})")
      .def("replace", &replace_soil,
           "A copy with parameters changed by their property names, in SI units and radians "
           "(friction_angle=0.6, k_c=900.0); validated as the loader validates")
      .def_property_readonly("id", [](const PySoil& s) { return s.soil.id; })
      .def_property_readonly("name", [](const PySoil& s) { return s.soil.name; })
      .def_property_readonly("source", [](const PySoil& s) { return s.soil.source; })
      .def(
          "to_dict", [](const PySoil& s) { return to_python(soil_json(s.soil)); },
          "The soil's parameters as a dict (SI units, radians)")
      .def("__repr__", [](const PySoil& s) { return "<terramech.Soil " + s.soil.id + ">"; });
  // The parameters every soil has, by their names in their sections (soil_schema.hpp).
  for (const SoilField& p : soil_schema()) {
    if (!p.in_every_soil) continue;
    const std::string doc =
        std::string(p.description) + " [" + (p.unit.empty() ? "-" : std::string(p.unit)) + "]";
    soil.def_property_readonly(
        std::string(p.name()).c_str(),
        [key = p.id](const PySoil& s) { return *soil_field(key).get(s.soil); }, doc.c_str());
  }

  py::class_<PyVehicle>(m, "Vehicle", "A vehicle of the library (SI units)")
      .def(py::init(&make_vehicle), py::arg("definition"),
           "A vehicle from a dict in the form of a vehicle file (values with their units; its "
           "id key is required)")
      .def("replace", &replace_vehicle,
           "A copy with design fields changed, in SI: v.replace(**{'wheels.diameter': 0.3}) "
           "(the fields a study varies; id and name too)")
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
      [](const py::object& id_or_path, const py::object& soil_dir) {
        return python::load_soil(id_or_path, soil_dir);
      },
      py::arg("id_or_path"), py::arg("soil_dir") = py::none(),
      "Loads a soil by id (in soil_dir, $TERRAMECH_SOIL_DIR or the project's soils/) or path");
  m.def(
      "load_vehicle",
      [](const py::object& id_or_path, const py::object& vehicle_dir) {
        return python::load_vehicle(id_or_path, vehicle_dir);
      },
      py::arg("id_or_path"), py::arg("vehicle_dir") = py::none(),
      "Loads a vehicle by id (in vehicle_dir, $TERRAMECH_VEHICLE_DIR or the project's "
      "vehicles/) or path");
  m.def("wheel", &wheel, py::arg("soil"), py::arg("diameter"), py::arg("width"), py::arg("load"),
        py::arg("slip") = 0.0, py::arg("gravity") = py::str("earth"),
        py::arg("model") =
            py::str(kDefaultWheelModel == WheelModel::bekker ? "bekker" : "wong-reece"),
        py::arg("grousers") = 0, py::arg("grouser_height") = 0.0,
        py::arg("bulldozing") = py::str(std::string(bulldozing_word(kDefaultBulldozing))),
        py::arg("n_slip") = py::none(), py::arg("soil_dir") = py::none(),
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
  m.def("compare", &compare, py::arg("soil"), py::arg("data"),
        "The wheel models against measured wheel tests (a CSV), as `terramech compare "
        "--format json` gives it; soil a Soil, an id or a path; compare's options as keywords "
        "(model, bulldozing, soil_dir)");
  m.def("mfp", &mfp, py::arg("vehicle") = py::none(),
        "The mean free path of `terramech mfp --format json` as Python objects; lengths [m]; "
        "mfp's options as keywords (diagonal, max_rock_height, rocks, mode, ...)");
  m.def("fit", &fit, py::arg("soil"), py::arg("data"), py::arg("params"),
        "Soil parameters fitted to measured wheel tests (a CSV), as `terramech fit --format "
        "json` gives it; params a list of soil keys; fit's options as keywords (model, fix, "
        "error, starts, ...), fix and error as dicts");
  m.def("drive", &drive, py::arg("vehicle"), py::arg("terrain"), py::arg("soil") = py::none(),
        py::arg("cell_size") = py::none(), py::arg("origin") = py::none(),
        "A quasi-static traverse, as `terramech drive --format json` gives it; terrain a DEM "
        "file, a 2-D height array [m] (row 0 northern; cell_size [m], origin the south-west "
        "corner [m]) or a terrain_generate site; drive's options as keywords (start=(x, y) [m], "
        "heading [rad], distance [m], speed [m/s], ...)");
  m.def("route", &route, py::arg("vehicle"), py::arg("terrain"), py::arg("start"), py::arg("goal"),
        py::arg("soil") = py::none(), py::arg("via") = py::none(),
        py::arg("cell_size") = py::none(), py::arg("origin") = py::none(),
        "The least-cost route, as `terramech route --format json` gives it: start and goal "
        "(x, y) [m], via a list of such points; terrain as drive takes it; route's options as "
        "keywords (cost='energy'|'time'|'distance', rocks_csv, speed, model, ...)");
  m.def("terrain_info", &terrain_info, py::arg("dem"), py::arg("cell_size") = py::none(),
        py::arg("origin") = py::none(),
        "What a DEM is (size, cells, extent, CRS, nodata cells, heights), as `terramech terrain "
        "info --format json` gives it");
  m.def("terrain_stats", &terrain_stats, py::arg("dem"), py::arg("cell_size") = py::none(),
        py::arg("origin") = py::none(),
        "The statistics of a DEM (a file, a height array or a terrain_generate site), as "
        "`terramech terrain stats --format json` gives them");
  m.def("terrain_traversability", &terrain_traversability, py::arg("dem"), py::arg("vehicle"),
        py::arg("soil") = py::none(), py::arg("cell_size") = py::none(),
        py::arg("origin") = py::none(),
        "Where a vehicle can go on a DEM (a file, a height array or a terrain_generate site), as "
        "`terramech terrain traversability --format json` summarises it, with the map as arrays: "
        "traversable, energy_per_metre_map [J/m], verdict (codes into verdicts)");
  m.def("_campaign", &campaign, py::arg("file"),
        "A campaign run in this process (threads), its JSON summary (terramech.campaign)");
  m.def("_campaign_task_count", &campaign_task_count, py::arg("file"),
        py::arg("vehicle_dir") = py::none(), py::arg("soil_dir") = py::none(),
        "The number of tasks of a campaign file");
  m.def("_campaign_row", &campaign_row, py::arg("file"), py::arg("task"),
        py::arg("vehicle_dir") = py::none(), py::arg("soil_dir") = py::none(),
        "One task of a campaign, run alone: its CSV line, the same bytes as in a whole run");
  m.def("_campaign_task_page", &campaign_task_page, py::arg("file"), py::arg("task"),
        py::arg("vehicle_dir") = py::none(), py::arg("soil_dir") = py::none(),
        "One task of a campaign, run alone: its drive page (or its route's), HTML");
  m.def(
      "_campaign_csv_header", [] { return app::campaign_csv_header(); },
      "The header line of a campaign's rows CSV");
  m.def("_campaign_open_csv", &campaign_open_csv, py::arg("file"), py::arg("csv"),
        py::arg("resume"), py::arg("vehicle_dir") = py::none(), py::arg("soil_dir") = py::none(),
        "Opens a campaign's rows CSV as the CLI's --csv does; the tasks already in it");
  m.def(
      "_campaign_check_dask",
      [](bool threads, bool csv, bool resume, bool only, bool scheduler, bool workers) {
        terramech::app::CampaignInputs in;
        if (threads) in.threads = "given";
        if (csv) in.csv = "given";
        in.resume = resume;
        if (only) in.only = "given";
        terramech::app::check_campaign_on_dask(in, scheduler, workers);
      },
      py::arg("threads"), py::arg("csv"), py::arg("resume"), py::arg("only"), py::arg("scheduler"),
      py::arg("workers"),
      "The library's checks of a campaign on Dask, each argument whether it was given");
  m.def("_campaign_summary", &campaign_summary, py::arg("file"), py::arg("rows_csv"),
        py::arg("vehicle_dir") = py::none(), py::arg("soil_dir") = py::none(),
        "The JSON summary of a campaign's rows CSV");
  m.def("terrain_generate", &terrain_generate,
        "A synthetic site, as `terramech terrain generate` makes it, in memory: heights [m] "
        "(rows x columns, row 0 northern), cell_size [m], origin [m], craters, rocks; its "
        "options as keywords (size [m], resolution [m], hurst, rms [m], seed, craters, rocks, "
        "...)");
}
