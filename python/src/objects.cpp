#include "objects.hpp"

#include <filesystem>
#include <optional>
#include <utility>

#include "convert.hpp"
#include "fields.hpp"
#include "terramech/app/inputs.hpp"
#include "terramech/catalog/catalog.hpp"
#include "terramech/error.hpp"

namespace terramech::python {

std::string directory_argument(const char* name, const py::handle& dir) {
  if (dir.is_none()) return "";
  return path_argument(name, dir);
}

std::string soil_spec(const py::handle& soil) {
  try {
    return path_argument("soil", soil);
  } catch (const InputError&) {
    const bool empty = py::isinstance<py::str>(soil) && py::len(soil) == 0;
    throw InputError("soil: must be a Soil (terramech.load_soil), an id or a path, got " +
                     (empty ? std::string("\"\"") : type_name(soil)));
  }
}

Soil resolve_soil(const py::handle& soil, const std::string& soil_dir) {
  if (py::isinstance<PySoil>(soil)) return soil.cast<const PySoil&>().soil;
  return app::find_soil(soil_spec(soil), soil_dir);
}

std::string vehicle_spec(const py::handle& vehicle) {
  try {
    return path_argument("vehicle", vehicle);
  } catch (const InputError&) {
    const bool empty = py::isinstance<py::str>(vehicle) && py::len(vehicle) == 0;
    throw InputError("vehicle: must be a Vehicle (terramech.load_vehicle), an id or a path, got " +
                     (empty ? std::string("\"\"") : type_name(vehicle)));
  }
}

Vehicle resolve_vehicle(const py::handle& vehicle, const std::string& vehicle_dir) {
  if (py::isinstance<PyVehicle>(vehicle)) return vehicle.cast<const PyVehicle&>().vehicle;
  const std::string spec = vehicle_spec(vehicle);
  return with_warnings([&] { return app::find_vehicle(spec, vehicle_dir); });
}

namespace {

// `spec` made absolute when it names a file rather than an id (as the CLI tells them apart: a
// '/' or a .yaml ending), and a directory made absolute.
std::string absolute_path(const std::string& spec) {
  return std::filesystem::absolute(spec).lexically_normal().string();
}

}  // namespace

PySoil load_soil(const py::handle& id_or_path, const py::handle& soil_dir) {
  if (py::isinstance<PySoil>(id_or_path)) return id_or_path.cast<PySoil>();
  std::string spec = soil_spec(id_or_path);
  std::string dir = directory_argument("soil_dir", soil_dir);
  Soil soil = app::find_soil(spec, dir);
  if (catalog::names_a_file(spec)) spec = absolute_path(spec);
  if (!dir.empty()) dir = absolute_path(dir);
  return PySoil{std::move(soil), spec, dir};
}

PyVehicle load_vehicle(const py::handle& id_or_path, const py::handle& vehicle_dir) {
  if (py::isinstance<PyVehicle>(id_or_path)) return id_or_path.cast<PyVehicle>();
  std::string spec = vehicle_spec(id_or_path);
  std::string dir = directory_argument("vehicle_dir", vehicle_dir);
  Vehicle vehicle = resolve_vehicle(id_or_path, dir);
  if (catalog::names_a_file(spec)) spec = absolute_path(spec);
  if (!dir.empty()) dir = absolute_path(dir);
  return PyVehicle{std::move(vehicle), spec, dir};
}

}  // namespace terramech::python
