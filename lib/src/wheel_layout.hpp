#pragma once
// The wheels of a vehicle as axles and ruts, with their normal loads on a slope (docs/models.md
// section 8). Internal to the library; shared by the closed-form and Wong-Reece evaluations.

#include <vector>

#include "terramech/vehicle/vehicle.hpp"

namespace terramech::detail {

/// One wheel's place and load. Wheels come rut by rut, front axle first in each rut.
struct WheelSlot {
  int axle = 0;  ///< 0 is the front (leading) axle
  int rut = 0;
  bool driven = true;
  double normal_load = 0.0;  ///< [N], 0 when the axle has lifted off
  bool on_ground = true;     ///< carries load
  bool leading = true;       ///< the first wheel of its rut on the ground: bulldozes
};

/// The wheels of `v` carrying `normal_total` [N] with `along_slope` [N] of weight along the
/// slope: equal axle loads, or with wheelbase and CG height the equal-stiffness distribution
/// with lift-off of the front axles. `transferred` says which; `tipped` that the vehicle tips
/// over backwards (the rear axle alone cannot balance the moment).
[[nodiscard]] std::vector<WheelSlot> wheel_layout(const Vehicle& v, double normal_total,
                                                  double along_slope, bool& transferred,
                                                  bool& tipped);

/// The same into `slots` (cleared first), reusing its capacity.
void wheel_layout(const Vehicle& v, double normal_total, double along_slope, bool& transferred,
                  bool& tipped, std::vector<WheelSlot>& slots);

}  // namespace terramech::detail
