// Vehicle performance with the Wong-Reece wheel (docs/models.md section 8, "with the Wong-Reece
// wheel"): every figure of a wheel depends on its slip, so the operating point and the maximum
// slope solve through the stress integrals.
#include "performance/vehicle_wong_reece.hpp"

#include "performance/equilibrium.hpp"
#include "performance/operating_point.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/models/slope.hpp"
#include "terramech/models/test_data_wheel.hpp"
#include "terramech/numerics/peak.hpp"
#include "terramech/numerics/root.hpp"
#include "vehicle/wheel_layout.hpp"

namespace terramech::detail {
namespace {

struct Wheel {
  WheelSlot slot;
  double r_g = 0.0;  // share of W sin(theta)
  double r_o = 0.0;  // share of f W cos(theta)
};

struct Layout {
  std::vector<Wheel> wheels;
  bool transferred = false;
  bool tipped = false;
  double along = 0.0;
  double other = 0.0;
};

Layout layout(const Vehicle& v, const PerformanceOptions& o) {
  const double w = weight(v);
  Layout l;
  const double normal_total = normal_load(w, o.slope);
  l.along = gravitational_resistance(w, o.slope);
  l.other = o.other_resistance_coefficient * normal_total;
  for (const auto& s : wheel_layout(v, normal_total, l.along, l.transferred, l.tipped)) {
    const double share = normal_total > 0.0 ? s.normal_load / normal_total : 0.0;
    l.wheels.push_back({s, l.along * share, l.other * share});
  }
  return l;
}

// A wheel lifted off the ground: no contact, no forces.
WongReeceResult airborne() {
  WongReeceResult r;
  r.converged = true;
  return r;
}

// Where a wheel's forces come from: the stress integrals, or the test data by pass number.
struct Source {
  const Vehicle& v;
  const WongReeceSoil& s;
  const TestDataWheel* data = nullptr;
  bool multipass = true;
};

// A test-data point in the stress-integral result's terms: thrust DP + R, resistance R (the
// towed wheel's, grown with the measured sinkage: TestDataPoint::resistance), entry angle from
// the measured sinkage.
WongReeceResult from_test_data(const TestDataWheel& d, double load, double slip, int pass) {
  const auto range = test_data_slip_range(d, load, pass);
  WongReeceResult r;
  if (!(range[0] <= range[1])) {  // no tested slip at this load (setting() refuses this)
    r.immobilised = true;
    return r;
  }
  const TestDataPoint p =
      evaluate_test_data_wheel(d, load, std::clamp(slip, range[0], range[1]), pass);
  r.converged = p.in_range;
  r.load = load;
  r.sinkage = p.sinkage;
  const double radius = 0.5 * d.diameter;
  r.angles.theta_1 = std::acos(std::clamp(1.0 - p.sinkage / radius, -1.0, 1.0));
  r.forces.vertical = load;
  r.forces.drawbar_pull = p.drawbar_pull;
  r.forces.torque = p.torque;
  r.forces.resistance = p.resistance;
  r.forces.thrust = p.drawbar_pull + p.resistance;
  return r;
}

bool gravity_differs(double a, double b) {
  return std::abs(a - b) > 1e-3 * std::max(a, b);
}

int pass_of(const Source& src, const Wheel& w) {
  return src.multipass ? w.slot.axle + 1 : 1;
}

WongReeceResult at(const Source& src, const Wheel& w, double slip) {
  if (!w.slot.on_ground) return airborne();
  const Vehicle& v = src.v;
  if (src.data) return from_test_data(*src.data, w.slot.normal_load, slip, pass_of(src, w));
  return evaluate_wong_reece_wheel(src.s, v.wheels->diameter, v.wheels->width, v.wheels->grousers,
                                   w.slot.normal_load, slip);
}

// The slips at which every wheel on the ground is defined: [-1, 1] for the stress integrals,
// the overlap of the tested slips at each wheel's load and pass for test data.
std::array<double, 2> slip_bounds(const Source& src, const Layout& l) {
  std::array<double, 2> b{-1.0, 1.0};
  if (!src.data) return b;
  for (const auto& w : l.wheels) {
    if (!w.slot.on_ground) continue;
    const auto r = test_data_slip_range(*src.data, w.slot.normal_load, pass_of(src, w));
    b[0] = std::max(b[0], r[0]);
    b[1] = std::min(b[1], r[1]);
  }
  return b;
}

// A wheel that is not driven is towed: its slip is where its torque vanishes (a skid, since the
// rim shears the soil forwards at zero slip), searched down to `lo`.
WongReeceResult towed(const Source& src, const Wheel& w, double lo) {
  if (!w.slot.on_ground) return airborne();
  const auto at_zero = at(src, w, 0.0);
  if (at_zero.immobilised || !(at_zero.forces.torque > 0.0) || lo >= 0.0) return at_zero;
  const auto at_lock = at(src, w, lo);
  if (at_lock.immobilised || at_lock.forces.torque >= 0.0) return at_lock;
  const auto root = find_root([&](double i) { return at(src, w, i).forces.torque; }, lo, 0.0,
                              at_lock.forces.torque, at_zero.forces.torque, 30, 60);
  return at(src, w, root.value);
}

// The vehicle's wheels on one slope, with the towed wheels solved once.
struct Setting {
  Source src;
  Layout l;
  double weight = 0.0;
  double lo = -1.0, hi = 1.0;  // slips at which the wheels are defined
  double limit = 0.8;          // the slip limit, within hi
  std::vector<WongReeceResult> towed;
};

Setting setting(const Vehicle& v, const SoilModel& soil, const PerformanceOptions& o) {
  const TestDataWheel* data = o.model == WheelModel::test_data ? o.test_data.get() : nullptr;
  Setting st{{v, soil.wong_reece, data, o.multipass}, layout(v, o), weight(v), -1.0, 1.0, 0.8, {}};
  const auto b = slip_bounds(st.src, st.l);
  st.lo = b[0];
  st.hi = b[1];
  if (data && !(st.lo < st.hi)) {
    throw InputError(data->origin +
                     ": the tested slips at the wheels' loads do not overlap; no operating point "
                     "can be read from the data");
  }
  st.limit = std::min(o.slip_limit, st.hi);
  for (const auto& w : st.l.wheels) {
    st.towed.push_back(w.slot.driven ? WongReeceResult{} : towed(st.src, w, std::min(st.lo, 0.0)));
  }
  return st;
}

// Net force along the slope with every driven wheel at `slip` [N]; -weight when a wheel is
// immobilised.
double net_pull(const Setting& st, double slip) {
  double dp = -(st.l.along + st.l.other);
  // Driven wheels of equal load (the ruts of a symmetric vehicle) have equal forces: each load
  // is solved once.
  struct Solved {
    double load;
    WongReeceResult result;
  };
  std::vector<Solved> solved;
  std::size_t k = 0;
  for (const auto& w : st.l.wheels) {
    WongReeceResult r;
    if (!w.slot.driven) {
      r = st.towed[k];
    } else {
      const auto it = std::find_if(solved.begin(), solved.end(),
                                   [&](const Solved& x) { return x.load == w.slot.normal_load; });
      if (it != solved.end()) {
        r = it->result;
      } else {
        r = at(st.src, w, slip);
        solved.push_back({w.slot.normal_load, r});
      }
    }
    ++k;
    if (r.immobilised) return -st.weight;
    dp += r.forces.drawbar_pull;
  }
  return dp;
}

// What each driven wheel must pull under local equilibrium: its share of the slope and other
// resistance, and its share by normal load of what the towed wheels cost.
std::vector<double> local_needs(const Setting& st) {
  double driven_normal = 0.0;
  double towed_resistance = 0.0;
  for (std::size_t k = 0; k < st.l.wheels.size(); ++k) {
    const auto& w = st.l.wheels[k];
    if (w.slot.driven) {
      driven_normal += w.slot.normal_load;
    } else {
      towed_resistance += w.r_g + w.r_o - st.towed[k].forces.drawbar_pull;
    }
  }
  std::vector<double> need(st.l.wheels.size(), 0.0);
  for (std::size_t k = 0; k < st.l.wheels.size(); ++k) {
    const auto& w = st.l.wheels[k];
    if (!w.slot.driven) continue;
    const double share = driven_normal > 0.0 ? w.slot.normal_load / driven_normal : 0.0;
    need[k] = w.r_g + w.r_o + towed_resistance * share;
  }
  return need;
}

bool driven_on_ground(const Wheel& w) {
  return w.slot.driven && w.slot.on_ground;
}

// The lowest slip the peak of the pull is sought from: 0, or the lowest tested slip above it.
double peak_from(const Setting& st) {
  return std::max(0.0, st.lo);
}

// The operating margin on this setting (operating_margin's definition).
double setting_margin(const Setting& st, const PerformanceOptions& o, bool each_only = false) {
  bool any = false;
  for (const auto& w : st.l.wheels)
    any = any || driven_on_ground(w);
  if (st.l.tipped || !any) return -st.weight;
  const auto together = [&] {
    return find_peak([&](double i) { return net_pull(st, i); }, peak_from(st), st.limit).value;
  };
  if (o.equilibrium == Equilibrium::common && !each_only) return together();
  const auto need = local_needs(st);
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < st.l.wheels.size(); ++k) {
    const auto& w = st.l.wheels[k];
    if (!driven_on_ground(w)) continue;
    const double best = find_peak(
                            [&](double i) {
                              const auto r = at(st.src, w, i);
                              return r.immobilised ? -st.weight : r.forces.drawbar_pull;
                            },
                            peak_from(st), st.limit)
                            .value;
    margin = std::min(margin, best - need[k]);
  }
  // Where one wheel alone cannot balance, the wheels push together (solve_slips).
  return each_only || margin >= 0.0 ? margin : std::max(margin, together());
}

void fill_element(ElementResult& e, const WongReeceResult& r, double slip, double radius,
                  double speed) {
  e.slip = slip;
  e.sinkage = r.sinkage;
  e.entry_angle = r.angles.theta_1;
  e.contact_length = radius * (std::sin(r.angles.theta_1) - std::sin(r.angles.theta_2));
  e.compaction_resistance = r.forces.resistance;
  e.bulldozing_resistance = 0.0;
  e.soil_thrust = r.forces.thrust;
  e.drawbar_pull = r.forces.drawbar_pull;
  e.immobilised = r.immobilised;
  e.large_sinkage = r.large_sinkage;
  e.has_torque = e.driven;
  e.torque = e.driven ? r.forces.torque : 0.0;
  if (e.driven && slip < 1.0) {
    e.angular_speed = speed / (radius * (1.0 - slip));
    e.power = e.torque * e.angular_speed;
  }
  e.power_unbounded = e.driven && e.on_ground && slip >= 1.0 && e.torque > 0.0;
}

// What a reader of a test-data result must know: where the figures come from, which tested
// pass served each pass, what was estimated or extrapolated, and where the tested slips end.
void add_test_data_warnings(VehiclePerformance& p, const Setting& st, const PerformanceOptions& o) {
  const TestDataWheel& d = *st.src.data;
  std::string passes;
  int highest = 1;
  for (const auto& w : st.l.wheels)
    highest = std::max(highest, pass_of(st.src, w));
  for (int pass = 1; pass <= highest; ++pass) {
    const int used = d.table.pass_used(WheelQuantity::drawbar_pull, pass);
    if (!passes.empty()) passes += ", ";
    passes += "pass " + std::to_string(pass) + " from tested pass " + std::to_string(used);
  }
  p.warnings.push_back("test-data wheels from " + d.origin + " (" + passes +
                       "); no bulldozing term beyond what the tests measured");
  if (!d.table.has(WheelQuantity::torque)) {
    p.warnings.push_back(
        "torque not measured: estimated as (D/2 + h) (DP(i) - DP(0)), the thrust "
        "above the towed wheel's resistance at the grouser-tip radius");
  }
  if (!d.table.has(WheelQuantity::sinkage)) {
    p.warnings.push_back("sinkage not measured: reported as 0");
  }
  bool extrapolated = false;
  for (const auto& w : st.l.wheels) {
    extrapolated =
        extrapolated || (w.slot.on_ground && (w.slot.normal_load < d.min_load * (1 - 1e-9) ||
                                              w.slot.normal_load > d.max_load * (1 + 1e-9)));
  }
  if (extrapolated) {
    p.warnings.push_back("outside validity: a wheel load lies outside the tested loads " +
                         format_number(d.min_load) + " to " + format_number(d.max_load) +
                         " N; its curves are the nearest load's scaled by the load "
                         "(docs/models.md, \"Test data as a wheel model\")");
    p.valid = false;
  }
  if (st.hi < o.slip_limit) {
    p.warnings.push_back("the tested slips end at " + format_number(st.hi) +
                         ", below the slip limit " + format_number(o.slip_limit) +
                         ": the operating point is sought up to " + format_number(st.hi));
  }
  if (gravity_differs(d.gravity, st.src.v.gravity)) {
    p.warnings.push_back("the tests were run at gravity " + format_number(d.gravity) +
                         " m/s^2, the vehicle's is " + format_number(st.src.v.gravity) +
                         " m/s^2: the soil's own weight under the wheel differs (RPAT)");
  }
}

}  // namespace

double operating_margin_wong_reece(const Vehicle& v, const SoilModel& soil,
                                   const PerformanceOptions& o, bool each_only) {
  return setting_margin(setting(v, soil, o), o, each_only);
}

VehiclePerformance evaluate_vehicle_wong_reece(const Vehicle& v, const SoilModel& soil,
                                               const PerformanceOptions& o) {
  const Setting st = setting(v, soil, o);
  const Layout& l = st.l;
  VehiclePerformance p;
  p.weight = st.weight;
  p.slope = o.slope;
  p.tipped = l.tipped;
  const TestDataWheel* data = st.src.data;
  // The radius slip is defined on: the grouser tips, for the stress integrals and for test data
  // alike (docs/models.md, "Test data as a wheel model").
  const double radius = effective_radius(v.wheels->diameter, v.wheels->grousers.height);
  OperatingPoint& op = p.operating_point;
  op.forced = o.slip.has_value();
  if (data && o.slip && (*o.slip < st.lo || *o.slip > st.hi)) {
    throw InputError("slip " + format_number(*o.slip) + " is outside the tested slips [" +
                     format_number(st.lo) + ", " + format_number(st.hi) + "] of " + data->origin);
  }

  // Common slip: the driven wheels' drawbar pulls balance the slope, the other resistance and
  // the towed wheels, at the smallest slip up to the peak of the pull at or below the limit.
  // Driven wheels may brake (negative slip) on a descent-like balance.
  const std::function<double(double)> f = [&](double i) { return net_pull(st, i); };
  const SlipRange range{st.lo, st.limit, st.hi};
  const BracketRoot root = peaked_root;
  const Balance common = balance_of(f, PullShape::peaked, range, std::nullopt, root);
  // The margin (setting_margin), whose common-equilibrium form is this peak, computed once.
  const bool any_driven = std::any_of(l.wheels.begin(), l.wheels.end(), driven_on_ground);
  const double margin = o.equilibrium == Equilibrium::local ? setting_margin(st, o)
                        : (l.tipped || !any_driven)         ? -st.weight
                                                            : common.best;
  op.margin = margin;
  op.feasible = margin >= 0.0;
  const auto need = local_needs(st);
  std::vector<double> slips(l.wheels.size(), 0.0);
  const SlipSolution solution = solve_slips(
      o.equilibrium, !l.tipped, common, l.wheels.size(),
      [&](std::size_t k) { return driven_on_ground(l.wheels[k]); },
      [&](std::size_t k, double i) {
        const auto r = at(st.src, l.wheels[k], i);
        return (r.immobilised ? -st.weight : r.forces.drawbar_pull) - need[k];
      },
      [&](std::size_t k, double i) { slips[k] = i; }, PullShape::peaked, range, o.slip, root);
  op.common_slip_feasible = solution.common_slip_feasible;
  op.common_slip = solution.common_slip;
  op.pushed_together = solution.pushed_together;
  op.shortfall = solution.shortfall;
  if (!op.feasible) op.slip_needed = solution.slip_needed;

  double max_torque = 0.0;
  for (std::size_t k = 0; k < l.wheels.size(); ++k) {
    const auto& w = l.wheels[k];
    ElementResult e;
    e.kind = ElementKind::wheel;
    e.axle = w.slot.axle;
    e.rut = w.slot.rut;
    e.leading = w.slot.leading;
    e.on_ground = w.slot.on_ground;
    e.driven = w.slot.driven;
    e.normal_load = w.slot.normal_load;
    e.radius = radius;
    e.gravitational_resistance = w.r_g;
    e.other_resistance = w.r_o;
    const auto r = w.slot.driven ? at(st.src, w, slips[k]) : st.towed[k];
    fill_element(e, r, w.slot.driven ? slips[k] : 0.0, radius, o.speed);
    if (!e.on_ground) e.large_sinkage = false;
    apply_clearance(v, e);
    if (e.driven && e.on_ground) {
      e.max_soil_thrust = at(st.src, w, st.limit).forces.thrust;
      e.required_thrust = e.soil_thrust;
      max_torque = std::max(max_torque, e.torque);
    }
    p.immobilised = p.immobilised || e.immobilised;
    p.valid = p.valid && !e.large_sinkage;
    p.elements.push_back(e);
  }
  p.valid = p.valid && !p.immobilised && !p.tipped;
  if (p.immobilised) op.feasible = false;
  add_up_totals(p, common.best);
  set_reason(p, any_driven);
  finish_operating_point(p, o, max_torque);
  add_common_warnings(p, v, l.transferred, o);
  for (const auto& e : p.elements) {
    if (e.large_sinkage && !e.immobilised) {
      p.warnings.push_back("outside validity: wheel sinkage " + format_number(e.sinkage, 3) +
                           " m exceeds D/4 (entry angle above 60 deg), where the soil pushed "
                           "ahead of the rim (left out of the stress integrals) is no longer "
                           "small");
      break;
    }
  }
  if (data) {
    add_test_data_warnings(p, st, o);  // also marks an extrapolated load outside validity
    if (!o.warnings) p.warnings.clear();
    return p;
  }
  if (!o.warnings) {
    p.warnings.clear();
    return p;
  }
  if (st.src.s.coefficients_assumed) {
    p.warnings.push_back(
        "the soil has no wong_reece section: c1 = 0.4, c2 = 0.3 and no rebound "
        "are assumed (Wong and Reece 1967)");
  }
  p.warnings.push_back(
      "Wong-Reece wheels: every wheel on virgin soil (no multi-pass), no "
      "bulldozing term");
  return p;
}

double drawbar_pull_at_slip_wong_reece(const Vehicle& v, const SoilModel& soil,
                                       const PerformanceOptions& o, double slip) {
  return net_pull(setting(v, soil, o), slip);
}

}  // namespace terramech::detail
