#pragma once
/// @file cost_table.hpp
/// The directional cost of a vehicle on one soil (docs/routes.md): for a heading on a slope,
/// the pitch and roll the vehicle takes, and the cost per metre it pays there, tabulated over
/// the pitch from the same evaluation `report` uses (evaluate_vehicle, max_climbable_slope), with
/// the no-go limits and their reasons.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// What a route minimises.
enum class RouteCost : std::uint8_t {
  energy,    ///< electrical energy, or braking energy downhill [J]
  time,      ///< time at the vehicle's speed [s]
  distance,  ///< length along the ground [m]
};

/// The CLI's word of a route cost ("energy", "time", "distance").
[[nodiscard]] const char* route_cost_name(RouteCost cost);

/// Why a move or a cell is no-go (docs/routes.md, "No-go").
enum class NoGo : std::uint8_t {
  go = 0,
  too_steep_up,    ///< pitch above the maximum climbable slope (the report's)
  too_steep_down,  ///< pitch downhill beyond what braking holds, or the tip-over angle
  roll,            ///< roll above the lateral tip-over angle, or above what the wheels'
                   ///< lateral force holds across the slope (or the given limit)
  rock,            ///< a rock taller than the negotiable height, dilated by the half-width
  nodata,          ///< no height in the DEM
  soil,            ///< no operating point on this soil even on level ground
};

/// The words of a no-go reason ("pitch above the maximum climbable slope", ...).
[[nodiscard]] const char* no_go_reason(NoGo verdict);

/// A no-go reason's short word, as campaigns count failures: "too steep", "too steep downhill",
/// "side slope", "rock", "nodata", "soil" ("heading" for `go`: a goal reachable only along
/// another heading than the one asked).
[[nodiscard]] const char* no_go_word(NoGo verdict);

/// The attitude of a vehicle on a plane.
struct SlopeAttitude {
  double pitch = 0.0;  ///< along the heading, positive uphill [rad]
  double roll = 0.0;   ///< Euler roll about the pitched forward axis, positive left side up [rad]
};

/// The pitch and roll on a plane of gradient angle `alpha` [rad], heading `psi` [rad] from the
/// uphill direction, counter-clockwise: `tan(pitch) = tan(alpha) cos(psi)` (models.md section
/// 14) and `sin(roll) = sin(alpha) sin(psi)` (the body's y axis square to the heading in the
/// plane; docs/routes.md derives it; the traverse's `atan(q / sqrt(1 + p^2))` is the same).
[[nodiscard]] SlopeAttitude attitude_on_slope(double alpha, double psi);

/// Settings of the table.
struct CostTableOptions {
  PerformanceOptions performance;  ///< model, slip limit, speed, efficiency (slope ignored)
  int pitches = 33;                ///< nodes uphill and as many downhill, >= 2
  double max_roll = 0.0;           ///< roll limit [rad]; 0: the lateral tip-over angle, else
                                   ///< 90 deg when the vehicle file lacks the CG height
};

namespace detail {

/// A tabulated curve read as the cost table and the route search read it: linear between
/// nodes uniform from 0 (`nodes[k] = k h`), clamped at the ends, at `u = t (1 / h)`. The
/// search keeps one per curve, so that a piece of a move costs no division; inline for it.
/// A view: the vectors must outlive it.
struct UniformCurve {
  const double* values = nullptr;
  std::size_t last = 0;   ///< index of the last node; 0: a constant (or no values: 0)
  double inv_step = 0.0;  ///< 1 / h [1 / unit of t]
  double constant = 0.0;  ///< the value when last == 0

  UniformCurve() = default;
  UniformCurve(const std::vector<double>& nodes, const std::vector<double>& v)
      : values(v.data()),
        last(v.size() >= 2 && nodes.size() >= 2 ? v.size() - 1 : 0),
        inv_step(last > 0 ? 1.0 / (nodes[1] - nodes[0]) : 0.0),
        constant(v.empty() ? 0.0 : v.front()) {}

  /// Where `t` lies on nodes of reciprocal step `inv_step`, the last `last` >= 1: the node k
  /// before it (k < last) and the fraction `f` in [0, 1] of the step past it.
  struct Place {
    std::size_t k = 0;
    double f = 0.0;
  };
  [[nodiscard]] static Place locate(double t, double inv_step, std::size_t last) {
    const double end = static_cast<double>(last);
    double u = t * inv_step;
    u = u > 0.0 ? (u < end ? u : end) : 0.0;
    std::size_t k = static_cast<std::size_t>(u);
    k = k < last ? k : last - 1;
    return {k, u - static_cast<double>(k)};
  }
  /// The value of `v` there (exactly a node's value at f = 0 or 1).
  [[nodiscard]] static double value(const double* v, Place p) {
    return (1.0 - p.f) * v[p.k] + p.f * v[p.k + 1];
  }

  /// The value at `t` >= 0 (the front's below 0).
  [[nodiscard]] double at(double t) const {
    if (last == 0) return constant;
    return value(values, locate(t, inv_step, last));
  }
};

}  // namespace detail

/// The directional cost of a vehicle on one soil. The nodes are uniform in tan(pitch), from 0
/// to just inside the maximum uphill and from 0 to the downhill limit, and the energy is linear
/// in tan(pitch) between them. Energies per metre along the ground [J/m].
struct CostTable {
  std::string soil;          ///< the soil's id
  bool level_ok = false;     ///< an operating point on level ground
  std::string reason;        ///< why not, when !level_ok
  double max_pitch = 0.0;    ///< uphill limit [rad]: the report's maximum climbable slope
  double max_descent = 0.0;  ///< downhill limit [rad], > 0
  double max_roll = 0.0;     ///< the tip-over roll, or the one given [rad]
  /// tan of the largest roll at which the wheels' lateral force holds the rover across the
  /// slope (the traverse's side hold) at each uphill node's slip [-]; empty when not computed
  /// (a roll limit given, or no wheels).
  std::vector<double> up_side_tan;
  double down_side_tan = 0.0;       ///< the same downhill (slip 0: braking wheels) [-]
  double speed = 0.1;               ///< the vehicle's speed [m/s]
  std::vector<double> up_tan;       ///< tan(pitch) of the uphill nodes, from 0 [-]
  std::vector<double> up_energy;    ///< the operating point's energy per metre [J/m]
  std::vector<double> down_tan;     ///< tan(|pitch|) of the downhill nodes, from 0 [-]
  std::vector<double> down_energy;  ///< driving or braking energy per metre, >= 0 [J/m]

  /// tan of the roll limit at a pitch of tangent `tan_pitch`: the tip-over roll's, or less
  /// where the side hold at that pitch's slip is less [-].
  [[nodiscard]] double roll_limit_tan(double tan_pitch) const;
  /// The same with `tan_max_roll` = tan(max_roll) given, for a caller that asks it of many
  /// pitches (the route search: one tan per table instead of one per piece of a move).
  [[nodiscard]] double roll_limit_tan(double tan_pitch, double tan_max_roll) const;
  /// Whether a pitch `pitch` [rad] and roll `roll` [rad] are possible, and if not why.
  [[nodiscard]] NoGo verdict(double pitch, double roll) const;
  /// The energy per metre along the ground [J/m] at `pitch` [rad] within the limits.
  [[nodiscard]] double energy_per_metre(double pitch) const;
  /// The energy per metre along the ground [J/m] at slope tangent `tan_pitch` [-] (positive
  /// uphill) within the limits: linear between the nodes.
  [[nodiscard]] double energy_at_tan(double tan_pitch) const;
  /// The cost per metre along the ground of `cost` at `tan_pitch`: energy [J/m], time 1/speed
  /// [s/m], distance 1 [-].
  [[nodiscard]] double cost_per_metre(RouteCost cost, double tan_pitch) const;
  /// The least cost per metre along the ground over the table [J/m, s/m or -]: a lower bound of
  /// every move's cost per horizontal metre, for the planner's heuristic.
  [[nodiscard]] double min_cost_per_metre(RouteCost cost) const;
};

// The table's curves through detail::UniformCurve, the arithmetic the route search uses on
// its own copy of them (route.cpp), so that both give the same values.

inline double CostTable::roll_limit_tan(double tan_pitch, double tan_max_roll) const {
  if (up_side_tan.empty()) return tan_max_roll;
  const double side =
      tan_pitch >= 0.0 ? detail::UniformCurve(up_tan, up_side_tan).at(tan_pitch) : down_side_tan;
  return side < tan_max_roll ? side : tan_max_roll;
}

inline double CostTable::energy_at_tan(double tan_pitch) const {
  return tan_pitch >= 0.0 ? detail::UniformCurve(up_tan, up_energy).at(tan_pitch)
                          : detail::UniformCurve(down_tan, down_energy).at(-tan_pitch);
}

inline double CostTable::cost_per_metre(RouteCost cost, double tan_pitch) const {
  switch (cost) {
    case RouteCost::time:
      return 1.0 / speed;
    case RouteCost::distance:
      return 1.0;
    case RouteCost::energy:
      break;
  }
  return energy_at_tan(tan_pitch);
}

/// The table of `vehicle` on `soil`: uphill, the operating point of evaluate_vehicle at each
/// node (the report's energy per metre) up to max_climbable_slope; downhill, with
/// `R(theta)` the compaction, bulldozing and other resistance and `W sin(theta)` the weight's
/// pull down the slope of the same evaluation at slope theta, the level energy scaled by the
/// net force `E_0 (R - W sin(theta)) / R_0` while it drives and the braking work
/// `W sin(theta) - R` per metre while it brakes (no regeneration), never negative, up to where
/// the braking force exceeds the driven elements' largest soil thrust or the longitudinal
/// tip-over angle.
/// @throws InputError for invalid options
[[nodiscard]] CostTable cost_table(const Vehicle& vehicle, const Soil& soil,
                                   const CostTableOptions& options);

}  // namespace terramech
