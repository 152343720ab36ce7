#pragma once
// Sections of a vehicle file that other files may also carry (a study's steering override).

#include "io/yaml_fields.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech::detail {

/// Reads a `steering` mapping: `type` skid (with `lateral_resistance_coefficient`), ackermann
/// or four-wheel (with `max_steer_angle`).
/// @throws InputError naming the file, line and key of the first problem
[[nodiscard]] Steering read_steering(Fields f, Locomotion locomotion);

}  // namespace terramech::detail
