#include "terramech/performance/vehicle_performance.hpp"

#include <functional>
#include <limits>
#include <numbers>

#include "performance/vehicle_closed_form.hpp"
#include "performance/vehicle_wong_reece.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/numerics/root.hpp"
#include "terramech/units/angle.hpp"
#include "terramech/vehicle/motor.hpp"

// The public vehicle evaluations: options checked once, then the closed form or the
// Wong-Reece / test-data wheels (two peers: vehicle_closed_form.hpp, vehicle_wong_reece.hpp),
// and the maximum slope over either.
namespace terramech {
namespace {

void check(bool ok, const char* field, const char* allowed, double value) {
  if (!ok) {
    throw InputError(std::string("performance option ") + field + " must be " + allowed + ", got " +
                     format_number(value, 3));
  }
}

// The motor limits (docs/models.md, "Motor limits"): at the operating point every driven wheel
// on the ground turns at its angular speed and needs its torque, which its motor must give.
// The margin becomes the smaller of the soil's and the motor's, (T_m(w) - T) / r_e, the pull
// the tightest wheel's motor has left [N], so that it is >= 0 exactly when the point is
// feasible and the maximum slope (the margin's zero) is bounded by the motors as well.
void apply_motor_limits(const Vehicle& v, VehiclePerformance& p, const PerformanceOptions& o) {
  OperatingPoint& op = p.operating_point;
  if (!v.wheels || !v.wheels->motor || o.slip || !op.feasible) return;
  const MotorEnvelope& motor = *v.wheels->motor;
  double margin = std::numeric_limits<double>::infinity();
  const ElementResult* tightest = nullptr;
  for (ElementResult& e : p.elements) {
    if (e.kind != ElementKind::wheel || !e.driven || !e.on_ground || !e.has_torque) continue;
    e.motor_torque = motor_torque_limit(motor, e.angular_speed);
    if (e.torque <= 0.0) continue;  // braking: the brakes hold it
    const double left = (*e.motor_torque - e.torque) / e.radius;
    if (left < margin) {
      margin = left;
      tightest = &e;
    }
  }
  if (!tightest) return;
  op.margin = std::min(op.margin, margin);
  if (margin >= 0.0) return;
  op.feasible = false;
  op.motor_limited = true;
  op.reason = "motor torque: " + element_label(tightest->kind, tightest->axle, tightest->rut) +
              " needs " + format_number(tightest->torque, 4) + " N m at " +
              format_number(tightest->angular_speed, 4) + " rad/s, its motor gives " +
              format_number(*tightest->motor_torque, 4) + " N m";
}

}  // namespace

// The wheel model applies to wheels; tracks and feet have their Bekker models only.
bool slip_dependent_wheels(const Vehicle& v, const PerformanceOptions& o) {
  return o.model != WheelModel::bekker && v.locomotion == Locomotion::wheeled;
}

void validate(const PerformanceOptions& o) {
  check(o.slope >= 0.0 && o.slope < 0.5 * std::numbers::pi, "slope", "in [0, 90) deg",
        o.slope / units::kRadiansPerDegree);
  if (o.slip) check(*o.slip >= 0.0 && *o.slip <= 1.0, "slip", "in [0, 1]", *o.slip);
  check(o.slip_limit > 0.0 && o.slip_limit < 1.0, "slip_limit", "in (0, 1)", o.slip_limit);
  check(o.efficiency >= 1e-3 && o.efficiency <= 1.0, "efficiency", "in [0.001, 1]", o.efficiency);
  check(o.speed >= 1e-6 && o.speed <= 100.0, "speed", "in [1e-6, 100] m/s", o.speed);
  check(o.other_resistance_coefficient >= 0.0 && o.other_resistance_coefficient < 1.0,
        "other_resistance_coefficient", "in [0, 1)", o.other_resistance_coefficient);
  if (o.model == WheelModel::test_data && !o.test_data) {
    throw InputError("the test-data wheel model needs its test data file");
  }
}

VehiclePerformance evaluate_vehicle(const Vehicle& v, const Soil& soil,
                                    const PerformanceOptions& o) {
  return evaluate_vehicle(v, make_soil_model(soil, v.gravity), o);
}

VehiclePerformance evaluate_vehicle(const Vehicle& v, const SoilModel& soil,
                                    const PerformanceOptions& o) {
  validate(o);
  VehiclePerformance p = slip_dependent_wheels(v, o)
                             ? detail::evaluate_vehicle_wong_reece(v, soil, o)
                             : detail::evaluate_vehicle_closed_form(v, soil, o);
  apply_motor_limits(v, p, o);
  return p;
}

double drawbar_pull_at_slip(const Vehicle& v, const SoilModel& soil, const PerformanceOptions& o,
                            double slip) {
  return slip_dependent_wheels(v, o) ? detail::drawbar_pull_at_slip_wong_reece(v, soil, o, slip)
                                     : detail::drawbar_pull_at_slip_closed_form(v, soil, o, slip);
}

double operating_margin(const Vehicle& v, const SoilModel& soil, const PerformanceOptions& o) {
  validate(o);
  const double m = slip_dependent_wheels(v, o) ? detail::operating_margin_wong_reece(v, soil, o)
                                               : detail::operating_margin_closed_form(v, soil, o);
  if (!(m >= 0.0) || !v.wheels || !v.wheels->motor) return m;
  // Where the soil balances, the motors must give the torques of the operating point too.
  PerformanceOptions quiet = o;
  quiet.warnings = false;
  quiet.slip.reset();
  return evaluate_vehicle(v, soil, quiet).operating_point.margin;
}

double each_element_margin(const Vehicle& v, const SoilModel& soil, const PerformanceOptions& o) {
  validate(o);
  return slip_dependent_wheels(v, o) ? detail::operating_margin_wong_reece(v, soil, o, true)
                                     : detail::operating_margin_closed_form(v, soil, o, true);
}

namespace {

// The largest slope with a non-negative `margin(slope)`: scanned in 1 deg steps up to 80 deg,
// then to 48 bits in the bracket. `evaluations` counts the calls.
MaxSlope largest_slope(const std::function<double(double)>& margin, int& evaluations) {
  MaxSlope m;
  const auto counted = [&](double slope) {
    ++evaluations;
    return margin(slope);
  };
  double lo = 0.0;
  double f_lo = counted(lo);
  if (!(f_lo >= 0.0)) return m;
  m.level_ok = true;
  constexpr double kStep = 1.0 * units::kRadiansPerDegree;
  constexpr double kTop = 80.0 * units::kRadiansPerDegree;
  for (int degrees = 1; degrees <= 80; ++degrees) {
    const double hi = degrees * kStep;
    const double f_hi = counted(hi);
    if (f_hi < 0.0) {
      // The largest slope with a non-negative margin, to 48 bits: the bracket's lower end.
      m.slope = find_root(counted, lo, hi, f_lo, f_hi).value;
      return m;
    }
    lo = hi;
    f_lo = f_hi;
  }
  m.slope = kTop;
  m.bounded = false;
  return m;
}

}  // namespace

MaxSlope max_climbable_slope(const Vehicle& v, const SoilModel& soil,
                             const PerformanceOptions& options) {
  validate(options);
  PerformanceOptions o = options;
  o.slip.reset();
  int evaluations = 0;
  MaxSlope m = largest_slope(
      [&](double slope) {
        o.slope = slope;
        return operating_margin(v, soil, o);
      },
      evaluations);
  if (o.equilibrium == Equilibrium::local && m.level_ok) {
    // Up to where every driven element balances alone (RPAT's local maximum slope).
    const MaxSlope each = largest_slope(
        [&](double slope) {
          o.slope = slope;
          return each_element_margin(v, soil, o);
        },
        evaluations);
    // The motors bound the slope the elements balance alone as they bound the common one.
    m.each_balanced = each.level_ok ? std::min(each.slope, m.slope) : 0.0;
  }
  m.evaluations = evaluations;
  return m;
}

}  // namespace terramech
