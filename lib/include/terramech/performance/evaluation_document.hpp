#pragma once
/// @file evaluation_document.hpp
/// The settings a vehicle was evaluated with (PerformanceOptions: model, bulldozing, slip limit,
/// equilibrium, multipass, speed, efficiency, other resistance, a forced slip), as the
/// `evaluation` object of every JSON result that evaluates a vehicle (report, drive,
/// traversability, dimension; docs/json.md) and as one line of text. Their defaults are
/// PerformanceOptions' own, the one set every command and the Python package start from.

#include <string>

#include "terramech/io/json.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// "common" or "local".
[[nodiscard]] const char* equilibrium_name(Equilibrium equilibrium);

/// "onset", "threshold", "none" or "full".
[[nodiscard]] const char* bulldozing_name(BulldozingOnset onset);

/// Every setting of `options` as `vehicle` is evaluated with (the model its running gear uses),
/// SI units: `model`, `bulldozing`, `slip_limit`, `equilibrium`, `multipass`, `speed` [m/s],
/// `efficiency`, `other_resistance_coefficient` and `slip` (null: the operating point).
[[nodiscard]] json::Value evaluation_json(const Vehicle& vehicle,
                                          const PerformanceOptions& options);

/// The same settings in one line, e.g. "wong-reece wheels, bulldozing onset, slip limit 0.8,
/// common equilibrium, multipass, 0.1 m/s, efficiency 1".
[[nodiscard]] std::string evaluation_line(const Vehicle& vehicle,
                                          const PerformanceOptions& options);

}  // namespace terramech
