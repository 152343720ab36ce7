#pragma once
/// @file curve.hpp
/// The curves the HTML report plots for one soil, and how they are computed.

#include <utility>
#include <vector>

#include "terramech/io/curve_point.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// The report's curves of one soil.
struct SoilCurves {
  std::vector<CurvePoint> drawbar_pull_vs_slip;   ///< DP/W [-] against slip [-], first slope
  std::vector<CurvePoint> drawbar_pull_vs_slope;  ///< DP/W at the slip limit against slope [deg]
  /// Operating-point electrical power [W] against slope [deg]; invalid where there is no
  /// operating point or its slip exceeds the slip limit.
  std::vector<CurvePoint> power_vs_slope;
  /// The operating point's largest torque per driven wheel [N m] against slope [deg] (what a
  /// motor is sized from); invalid where power_vs_slope is, and for tracks and legs.
  std::vector<CurvePoint> torque_vs_slope;
  /// DP/W against slip at further requested slopes (the second to the sixth of them, evenly
  /// chosen when more are asked), each with its slope [rad].
  std::vector<std::pair<double, std::vector<CurvePoint>>> drawbar_pull_vs_slip_at;
};

/// The curves of `vehicle` on `soil` with `options`: slips 0 to 1 by 0.02 on the first of
/// `slopes` [rad] (and on up to five more of them), and whole degrees from 0 to the largest of
/// `slopes` (at least 1 deg).
[[nodiscard]] SoilCurves soil_curves(const Vehicle& vehicle, const SoilModel& soil,
                                     const PerformanceOptions& options,
                                     const std::vector<double>& slopes);

}  // namespace terramech
