#pragma once
/// @file vehicle_json.hpp
/// A vehicle as JSON (`vehicle show --format json`, Python's `Vehicle.to_dict()`): every field
/// of the file as read, SI units (angles in radians, docs/json.md), null for an optional value
/// the file does not give.

#include "terramech/io/json.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// The word of a steering kind as vehicle files spell it (`skid`, `ackermann`, `four-wheel`).
[[nodiscard]] const char* steering_word(SteeringKind kind);

/// The word of a suspension as vehicle files spell it (`rigid`, `rocker-bogie`).
[[nodiscard]] const char* suspension_word(Chassis::Suspension suspension);

/// Every field of `vehicle`, SI units; null for an optional value it lacks.
[[nodiscard]] json::Value vehicle_json(const Vehicle& vehicle);

}  // namespace terramech
