#pragma once
/// @file dimensioning_document.hpp
/// The documents of a locomotion dimensioning (docs/json.md, `dimension`): JSON and the text
/// table of each case's figures, the worst cases, the uncertainty factors and the design
/// values.

#include <string>

#include "terramech/io/json.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/traverse/dimensioning.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// The dimensioning of `vehicle` on `soil` with the wheel options `performance` as JSON: each
/// case's status and figures, the worst value of each figure with its case, the factors and
/// margin, and the design values. SI units: torques [N m], power [W], specific energy [J/m],
/// slip [-].
[[nodiscard]] json::Value dimension_json(const Dimensioning& dimensioning, const Vehicle& vehicle,
                                         const Soil& soil, const PerformanceOptions& performance);

/// The dimensioning as a text table (the same units, factors in %), with a warning for each
/// case that did not arrive and the worst case of each figure.
[[nodiscard]] std::string dimension_text(const Dimensioning& dimensioning, const Vehicle& vehicle,
                                         const Soil& soil, const PerformanceOptions& performance);

}  // namespace terramech
