#pragma once
/// @file verdict.hpp
/// The one verdict of a vehicle evaluation, derived in one place from its figures: every
/// output (text, JSON, CSV, Markdown, HTML, design studies) prints this and nothing else.

#include <string>
#include <string_view>
#include <vector>

#include "terramech/performance/vehicle_performance.hpp"

namespace terramech {

/// What an evaluation says about the vehicle on its soil and slope, worst first.
enum class Status {
  immobilised,       ///< an element sinks to its limit (wheel radius, or the belly)
  tips_over,         ///< the vehicle tips over backwards
  forced_slip,       ///< evaluated at a forced slip: not an operating point
  cannot_climb,      ///< no balance at or below the slip limit
  outside_validity,  ///< feasible, but some figure is outside its model's validity
  ok,                ///< feasible and valid
};

/// Every status that applies to `p`, worst first; `{Status::ok}` when none else does. An
/// infeasible result that is also outside its model's validity lists both.
[[nodiscard]] std::vector<Status> statuses(const VehiclePerformance& p);

/// The worst status of `p`, the first of statuses(p).
[[nodiscard]] Status status(const VehiclePerformance& p);

/// The status as a JSON/CSV word: "ok", "outside_validity", "cannot_climb", "forced_slip",
/// "tips_over", "immobilised".
[[nodiscard]] std::string_view status_name(Status s);

}  // namespace terramech
