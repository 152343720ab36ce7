#pragma once
// A soil as JSON: the object of `terramech soil show --format json`, which the Python module's
// Soil.to_dict() returns too.

#include "terramech/io/json.hpp"
#include "terramech/soil/soil.hpp"

namespace terramech::cli {

/// Every parameter of `soil` in SI units and radians (keys as in its YAML file: docs/soils.md),
/// with its provenance (`assumed`, `uncertainty`) and notes.
[[nodiscard]] json::Value soil_json(const Soil& soil);

}  // namespace terramech::cli
