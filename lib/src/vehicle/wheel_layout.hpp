#pragma once
// The wheels of a vehicle as axles and ruts, with their normal loads on a slope (docs/models.md
// section 8). Internal to the library; shared by the closed-form and Wong-Reece evaluations.

#include <array>
#include <optional>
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

/// One side of a rocker-bogie on an incline (docs/traverse.md, "Rocker-bogie loads"): wheel
/// centres along the body at `front`, `middle` and `rear` [m], the rocker pivot at `rocker`
/// and the bogie pivot at `bogie` [m], both on the line of the axles they join.
struct RockerSide {
  double front = 0.0, middle = 0.0, rear = 0.0;
  double rocker = 0.0, bogie = 0.0;
};

/// The pivots' body x [m] of a rocker-bogie side with wheels at `front`, `middle`, `rear` [m]:
/// the chassis's, else the bogie's midway between the middle and rear wheels and the rocker's
/// where the front wheel carries a third of the side.
[[nodiscard]] RockerSide rocker_side(const Chassis& c, double front, double middle, double rear);

/// The pivots and wheels of a side of `v` when it is a rocker-bogie (six wheels, three a rut)
/// whose wheels can be placed: by its `wheel_positions` (the first rut), else at `+-L/2` and 0
/// from its wheelbase L; nullopt otherwise.
[[nodiscard]] std::optional<RockerSide> rocker_bogie_side(const Vehicle& v);

/// The normal loads [N] of the front, middle and rear wheels of a side carrying `normal` [N]
/// on an incline with `tan_theta` [-] (> 0 nose up), wheels of radius `radius` [m], and the CG
/// `cg_height` [m] above the ground over the rocker pivot. Moment balances of the rocker and
/// the bogie with the body's moment through the differential, the wheels' tangential forces
/// at the ground taken as their slope shares `N tan(theta)`:
///   `N_f = S (L_b - (h - r) tan) / (L_f + L_b + r tan)`, `N_b = S - N_f`,
///   `N_m = N_b (L_r - r tan) / (L_m + L_r)`, `N_r = N_b - N_m`,
/// with `L_f, L_b` the front wheel's and the bogie pivot's distances from the rocker pivot and
/// `L_m, L_r` the middle and rear wheels' from the bogie pivot. Without a CG height, the
/// lever-arm shares (`h = r = 0`). Sets `lifts` when a share would be negative (the rover tips
/// over), the loads then clamped at 0.
[[nodiscard]] std::array<double, 3> rocker_bogie_loads(const RockerSide& side, double normal,
                                                       double tan_theta, double radius,
                                                       std::optional<double> cg_height,
                                                       bool& lifts);

/// The wheels of `v` carrying `normal_total` [N] with `along_slope` [N] of weight along the
/// slope: equal axle loads, or with wheelbase and CG height the equal-stiffness distribution
/// with lift-off of the front axles. A rocker-bogie (rocker_bogie_side) has its own statics
/// instead: rocker_bogie_loads, the lever-arm shares of its pivots without a CG height.
/// `transferred` says that the loads move with the slope (a CG height is known); `tipped` that
/// the vehicle tips over backwards (the rear axle alone cannot balance the moment).
[[nodiscard]] std::vector<WheelSlot> wheel_layout(const Vehicle& v, double normal_total,
                                                  double along_slope, bool& transferred,
                                                  bool& tipped);

/// The same into `slots` (cleared first), reusing its capacity.
void wheel_layout(const Vehicle& v, double normal_total, double along_slope, bool& transferred,
                  bool& tipped, std::vector<WheelSlot>& slots);

}  // namespace terramech::detail
