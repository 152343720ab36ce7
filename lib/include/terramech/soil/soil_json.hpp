#pragma once
/// @file soil_json.hpp
/// A soil as JSON: the object of `terramech soil show --format json` and `soil list/export
/// --format json`, which the Python module's Soil.to_dict() returns too (docs/json.md). Built
/// from the soil schema (soil_schema.hpp).

#include "terramech/io/json.hpp"
#include "terramech/soil/soil.hpp"

namespace terramech {

/// Every parameter of `soil` in SI units and radians (keys as in its YAML file: docs/soils.md),
/// with its provenance (`assumed`, `uncertainty`) and notes.
[[nodiscard]] json::Value soil_json(const Soil& soil);

}  // namespace terramech
