#pragma once
// The figures and warnings of an operating point, from the elements once their slips are known.
// Internal; shared by the closed-form and Wong-Reece vehicle evaluations, so that both say the
// same thing about the same numbers.

#include <algorithm>
#include <optional>
#include <string>

#include "terramech/io/format.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/vehicle/provenance.hpp"
#include "vehicle/wheel_layout.hpp"

namespace terramech::detail {

/// An element that sinks to the vehicle's ground clearance puts the belly on the soil: it is
/// immobilised (and outside validity) whatever its model says.
inline void apply_clearance(const Vehicle& v, ElementResult& e) {
  if (v.geometry.ground_clearance && e.on_ground && e.sinkage >= *v.geometry.ground_clearance) {
    e.immobilised = true;
    e.large_sinkage = true;
  }
}

/// The reason of an operating point that is not one, from the flags already set (`feasible`,
/// `forced`, `immobilised`, `tipped`); a forced slip is never feasible.
inline void set_reason(VehiclePerformance& p, bool any_driven) {
  OperatingPoint& op = p.operating_point;
  if (!any_driven) {
    op.reason = "no driven element on the ground";
  } else if (p.immobilised) {
    op.reason = "immobilised: an element sinks to its limit";
  } else if (p.tipped) {
    op.reason = "tips over backwards on this slope";
  } else if (!op.feasible) {
    op.reason =
        "cannot climb: the soil cannot give the thrust this slope needs at or below the slip "
        "limit";
  }
  if (op.forced) {
    op.feasible = false;
    if (op.reason.empty()) op.reason = "forced slip: not an operating point";
  }
}

/// Adds up the elements' forces into the totals: each resistance, the soil thrust, the drawbar
/// pull they leave (the net force along the slope) and its ratio to the weight, with
/// `max_drawbar_pull` [N], the net pull at the slip limit (or its peak at or below it).
inline void add_up_totals(VehiclePerformance& p, double max_drawbar_pull) {
  PerformanceTotals& t = p.totals;
  for (const auto& e : p.elements) {
    t.compaction_resistance += e.compaction_resistance;
    t.bulldozing_resistance += e.bulldozing_resistance;
    t.gravitational_resistance += e.gravitational_resistance;
    t.other_resistance += e.other_resistance;
    t.soil_thrust += e.soil_thrust;
  }
  t.drawbar_pull = t.soil_thrust - t.compaction_resistance - t.bulldozing_resistance -
                   t.gravitational_resistance - t.other_resistance;
  t.drawbar_pull_to_weight = t.drawbar_pull / p.weight;
  t.max_drawbar_pull = max_drawbar_pull;
  t.max_drawbar_pull_to_weight = max_drawbar_pull / p.weight;
  p.operating_point.net_force = t.drawbar_pull;
}

/// Sets slip (the largest over the driven elements), mechanical power (sum of their `power`),
/// electrical power, energy per metre and torque per driven wheel. A result that is neither
/// feasible nor at a forced slip only gets slip 1; a driven wheel at slip 1 makes power and
/// energy unbounded.
inline void finish_operating_point(VehiclePerformance& p, const PerformanceOptions& o,
                                   std::optional<double> torque_per_driven_wheel) {
  OperatingPoint& op = p.operating_point;
  if (!op.feasible && !op.forced) {
    op.slip = 1.0;
    return;
  }
  for (const auto& e : p.elements) {
    if (!e.driven || !e.on_ground) continue;
    op.slip = std::max(op.slip, e.slip);
    op.mechanical_power += e.power;
    op.power_unbounded = op.power_unbounded || e.power_unbounded;
  }
  op.torque_per_driven_wheel = torque_per_driven_wheel;
  op.electrical_power = std::max(0.0, op.mechanical_power) / o.efficiency;
  op.energy_per_metre = op.electrical_power / o.speed;
  if (op.power_unbounded) {
    op.mechanical_power = 0.0;
    op.electrical_power = 0.0;
    op.energy_per_metre = 0.0;
  }
}

/// The warnings of add_common_warnings but the vehicle's provenance.
inline void add_balance_warnings(VehiclePerformance& p, const Vehicle& v, bool transferred,
                                 const PerformanceOptions& o) {
  const OperatingPoint& op = p.operating_point;
  if (p.tipped) {
    p.warnings.push_back(
        "tips over backwards on this slope: the rear axle alone cannot carry the "
        "moment of the weight (tan(slope) > (wheelbase/2)/cg_height)");
  }
  if (p.immobilised) {
    for (const auto& e : p.elements) {
      if (!e.immobilised) continue;
      const bool belly = v.geometry.ground_clearance && e.sinkage >= *v.geometry.ground_clearance;
      std::string what = e.kind == ElementKind::wheel
                             ? "a wheel on axle " + std::to_string(e.axle + 1)
                         : e.kind == ElementKind::track ? std::string("a track")
                                                        : std::string("a foot");
      p.warnings.push_back(
          "immobilised: " + what +
          (belly ? " sinks " + format_number(e.sinkage, 3) + " m, to the ground clearance " +
                       format_number(*v.geometry.ground_clearance, 3) + " m (belly on the soil)"
                 : " sinks to its radius"));
      break;
    }
  }
  const std::optional<RockerSide> rocker = rocker_bogie_side(v);
  if (rocker && !transferred) {
    bool lifts = false;
    const auto n = rocker_bogie_loads(*rocker, 1.0, 0.0, 0.0, std::nullopt, lifts);
    p.warnings.push_back(
        "rocker-bogie loads are the lever-arm shares of its pivots, front/middle/rear " +
        format_number(n[0], 3) + "/" + format_number(n[1], 3) + "/" + format_number(n[2], 3) +
        " of a side (the vehicle file gives no cg_height for load transfer)");
  } else if (v.locomotion == Locomotion::wheeled && v.wheels->per_rut > 1 && !transferred) {
    const bool no_base = !v.geometry.wheelbase;
    const bool no_cg = !v.geometry.cg_height;
    p.warnings.push_back(std::string("loads split equally between axles (the vehicle file gives "
                                     "no ") +
                         (no_base && no_cg ? "wheelbase and no cg_height"
                          : no_base        ? "wheelbase"
                                           : "cg_height") +
                         " for load transfer)");
  }
  if (op.forced) {
    p.warnings.push_back(
        "forced slip " + format_number(*o.slip, 3) + ": not an operating point; the net force " +
        format_number(op.net_force, 3) + " N " +
        (op.net_force > 0.0 ? "would accelerate the vehicle" : "would decelerate the vehicle"));
    if (op.power_unbounded) {
      p.warnings.push_back(
          "slip 1: the driven wheels spin in place, power and energy per metre "
          "are unbounded");
    }
    return;
  }
  if (!op.feasible && !p.immobilised && !p.tipped &&
      std::any_of(p.elements.begin(), p.elements.end(),
                  [](const ElementResult& e) { return e.driven && e.on_ground; })) {
    std::string text = "cannot climb: " + format_number(op.shortfall, 3) +
                       " N of drawbar pull missing at the slip limit " +
                       format_number(o.slip_limit, 3);
    text += op.slip_needed ? " (a balance needs slip " + format_number(*op.slip_needed, 3) + ")"
                           : " (no balance below slip 1)";
    p.warnings.push_back(text);
  }
  if (op.pushed_together) {
    p.warnings.push_back(
        "local equilibrium: some driven elements cannot balance the resistance acting on them "
        "alone, so every driven element pushes at the common slip " +
        format_number(op.common_slip, 3) +
        " (as the traverse does); the figures are the common equilibrium's");
  }
}

/// The warnings both wheel models give, each once: tip-over, the load split, cannot climb with
/// its shortfall, a forced slip that does not balance, and last the vehicle's values that no
/// source states (provenance_warnings).
inline void add_common_warnings(VehiclePerformance& p, const Vehicle& v, bool transferred,
                                const PerformanceOptions& o) {
  add_balance_warnings(p, v, transferred, o);
  for (std::string& w : provenance_warnings(v))
    p.warnings.push_back(std::move(w));
}

}  // namespace terramech::detail
