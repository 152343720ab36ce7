#pragma once
// Vehicle performance with the Bekker closed-form wheels, tracks and feet. Internal; reached
// through evaluate_vehicle (vehicle_evaluation.cpp) with PerformanceOptions::model =
// WheelModel::bekker, or for tracks and feet whatever the model.

#include "terramech/performance/vehicle_performance.hpp"

namespace terramech::detail {

/// evaluate_vehicle with closed-form elements; `o` already validated.
[[nodiscard]] VehiclePerformance evaluate_vehicle_closed_form(const Vehicle& v,
                                                              const SoilModel& soil,
                                                              const PerformanceOptions& o);

/// The operating margin (operating_margin) with closed-form elements [N]; with `each_only`,
/// local equilibrium's own (each_element_margin).
[[nodiscard]] double operating_margin_closed_form(const Vehicle& v, const SoilModel& soil,
                                                  const PerformanceOptions& o,
                                                  bool each_only = false);

/// Net drawbar pull [N] with every driven element at `slip` and the others towed.
[[nodiscard]] double drawbar_pull_at_slip_closed_form(const Vehicle& v, const SoilModel& soil,
                                                      const PerformanceOptions& o, double slip);

}  // namespace terramech::detail
