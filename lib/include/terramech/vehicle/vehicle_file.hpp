#pragma once
/// @file vehicle_file.hpp
/// Strict loading of vehicle files (`vehicles/<id>.yaml`). The schema is in docs/vehicles.md.

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// A vehicle file as loaded: the vehicle, and what the loader accepted but a user should hear.
struct LoadedVehicle {
  Vehicle vehicle;
  std::vector<std::string> warnings;  ///< one line each, `file:line: key: message`
};

/// Loads and validates one vehicle file. The vehicle's id is the file name without `.yaml`
/// (a copied file is the vehicle of its new name); its `id` key may be left out, and one that
/// differs from the file name is a warning. Only a file name that is not an id (upper case,
/// spaces) takes the `id` key's value instead.
/// @throws InputError naming the file, line and key of the first problem.
[[nodiscard]] LoadedVehicle read_vehicle_file(const std::filesystem::path& path);

/// read_vehicle_file(path).vehicle, its warnings dropped.
/// @throws InputError as read_vehicle_file
[[nodiscard]] Vehicle load_vehicle_file(const std::filesystem::path& path);

/// Parses and validates vehicle YAML text; `origin` names it in errors. Its `id` key is
/// required and, when `expected_id` is not empty, must equal it (text has no file name to
/// take the id from).
/// @throws InputError as load_vehicle_file
[[nodiscard]] Vehicle parse_vehicle(std::string_view yaml_text, const std::string& origin,
                                    const std::string& expected_id = "");

/// The vehicle file `template_file` with `id` and each dotted key of `values` set (values as
/// YAML scalars, units included: `0.05 m`; a missing key is added, with its section) and all
/// else of the file kept as written (comments, layout, units): how a derived vehicle, such as
/// the design of a study, is written. In a file with a `provenance:` section each value set
/// (not the name, notes or evaluation options) gets the entry `assumed: WHY`, `why` or by
/// default "set for vehicle ID in place of the value of FILE", in place of the template's.
/// Validated as a vehicle file of id `id` before it is returned.
/// @throws InputError when the file cannot be read, a key names a section, or the result
///   does not validate
[[nodiscard]] std::string edit_vehicle_file(
    const std::filesystem::path& template_file, const std::string& id,
    const std::vector<std::pair<std::string, std::string>>& values, const std::string& why = "");

/// The gravity [m/s^2] of a named body (`earth`, `mars`, `moon`).
/// @throws InputError for any other name
[[nodiscard]] double body_gravity(std::string_view body);

}  // namespace terramech
