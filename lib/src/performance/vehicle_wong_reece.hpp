#pragma once
// Vehicle performance with the Wong-Reece wheel. Internal; reached through evaluate_vehicle
// with PerformanceOptions::model = WheelModel::wong_reece.

#include "terramech/performance/vehicle_performance.hpp"

namespace terramech::detail {

[[nodiscard]] VehiclePerformance evaluate_vehicle_wong_reece(const Vehicle& v,
                                                             const SoilModel& soil,
                                                             const PerformanceOptions& o);

/// The operating margin (operating_margin) with Wong-Reece wheels [N]; with `each_only`,
/// local equilibrium's own (each_element_margin).
[[nodiscard]] double operating_margin_wong_reece(const Vehicle& v, const SoilModel& soil,
                                                 const PerformanceOptions& o,
                                                 bool each_only = false);

/// Net drawbar pull [N] with every driven wheel at `slip` and the others towed.
[[nodiscard]] double drawbar_pull_at_slip_wong_reece(const Vehicle& v, const SoilModel& soil,
                                                     const PerformanceOptions& o, double slip);

}  // namespace terramech::detail
