#pragma once
// The soils and vehicles of the Python module: Soil and Vehicle objects, and the lookup of a
// soil or vehicle by object, id or path, as the CLI looks them up.

#include <pybind11/pybind11.h>

#include <string>

#include "terramech/io/json.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech::python {

namespace py = pybind11;

/// A loaded soil (terramech.Soil), with how it was named, so that a CLI command can name it
/// again.
struct PySoil {
  Soil soil;
  std::string spec;      ///< the id or path it was loaded by
  std::string soil_dir;  ///< the directory it was looked up in ("": the default)
};

/// A loaded vehicle (terramech.Vehicle), with how it was named.
struct PyVehicle {
  Vehicle vehicle;
  std::string spec;         ///< the id or path it was loaded by
  std::string vehicle_dir;  ///< the directory it was looked up in ("": the default)
};

/// A directory argument (soil_dir, vehicle_dir): "" for None (the CLI's default lookup), else
/// the path.
/// @throws InputError naming `name` for anything but None, a str or an os.PathLike
[[nodiscard]] std::string directory_argument(const char* name, const py::handle& dir);

/// The id or path of a soil given as a str or an os.PathLike.
/// @throws InputError otherwise
[[nodiscard]] std::string soil_spec(const py::handle& soil);

/// The id or path of a vehicle given as a str or an os.PathLike.
/// @throws InputError otherwise
[[nodiscard]] std::string vehicle_spec(const py::handle& vehicle);

/// The soil named by a Soil, an id or a path (looked up in `soil_dir` as --soil-dir does; "":
/// the CLI's default).
/// @throws InputError for an unknown soil or a bad file
[[nodiscard]] Soil resolve_soil(const py::handle& soil, const std::string& soil_dir);

/// The vehicle named by a Vehicle, an id or a path (looked up in `vehicle_dir`).
/// @throws InputError for an unknown vehicle or a bad file
[[nodiscard]] Vehicle resolve_vehicle(const py::handle& vehicle, const std::string& vehicle_dir);

/// terramech.load_soil: the soil of an id or path (a Soil as it is), looked up in `soil_dir`
/// (None: the default); a path and the directory are kept absolute, so that a CLI command given
/// the Soil later finds the same file from any working directory.
/// @throws InputError for an unknown soil, a bad file or a bad argument
[[nodiscard]] PySoil load_soil(const py::handle& id_or_path, const py::handle& soil_dir);

/// terramech.load_vehicle, as load_soil.
/// @throws InputError for an unknown vehicle, a bad file or a bad argument
[[nodiscard]] PyVehicle load_vehicle(const py::handle& id_or_path, const py::handle& vehicle_dir);

}  // namespace terramech::python
