// Vehicle performance with the Wong-Reece wheel (docs/models.md section 8, "with the Wong-Reece
// wheel"): every figure of a wheel depends on its slip, so the operating point and the maximum
// slope solve through the stress integrals.
#include "vehicle_wong_reece.hpp"

#include "operating_point.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>

#include "terramech/io/format.hpp"
#include "terramech/models/slope.hpp"
#include "terramech/numerics/peak.hpp"
#include "terramech/numerics/root.hpp"
#include "wheel_layout.hpp"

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

WongReeceResult at(const Vehicle& v, const WongReeceSoil& s, const Wheel& w, double slip) {
  if (!w.slot.on_ground) return airborne();
  return evaluate_wong_reece_wheel(s, v.wheels->diameter, v.wheels->width, v.wheels->grousers,
                                   w.slot.normal_load, slip);
}

// A wheel that is not driven is towed: its slip is where its torque vanishes (a skid, since the
// rim shears the soil forwards at zero slip).
WongReeceResult towed(const Vehicle& v, const WongReeceSoil& s, const Wheel& w) {
  if (!w.slot.on_ground) return airborne();
  const auto at_zero = at(v, s, w, 0.0);
  if (at_zero.immobilised || !(at_zero.forces.torque > 0.0)) return at_zero;
  const auto at_lock = at(v, s, w, -1.0);
  if (at_lock.immobilised || at_lock.forces.torque >= 0.0) return at_lock;
  const auto root = find_root([&](double i) { return at(v, s, w, i).forces.torque; }, -1.0, 0.0,
                              at_lock.forces.torque, at_zero.forces.torque, 30, 60);
  return at(v, s, w, root.value);
}

std::vector<WongReeceResult> towed_all(const Vehicle& v, const WongReeceSoil& s, const Layout& l) {
  std::vector<WongReeceResult> out;
  for (const auto& w : l.wheels)
    out.push_back(w.slot.driven ? WongReeceResult{} : towed(v, s, w));
  return out;
}

// The vehicle's wheels on one slope, with the towed wheels solved once.
struct Setting {
  const Vehicle& v;
  const WongReeceSoil& s;
  Layout l;
  std::vector<WongReeceResult> towed;
  double weight;
};

Setting setting(const Vehicle& v, const SoilModel& soil, const PerformanceOptions& o) {
  Layout l = layout(v, o);
  auto t = towed_all(v, soil.wong_reece, l);
  return {v, soil.wong_reece, std::move(l), std::move(t), weight(v)};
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
        r = at(st.v, st.s, w, slip);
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

// A balance of `f` (rising from slip -1 to its peak): the slip in [-1, peak] where it crosses 0.
double balance_slip(const std::function<double(double)>& f, const Peak& peak) {
  const double f_low = f(-1.0);
  if (f_low >= 0.0) return -1.0;
  return find_root(f, -1.0, peak.x, f_low, peak.value, 40, 80).value;
}

// The operating margin on this setting (operating_margin's definition).
double margin_of(const Setting& st, const PerformanceOptions& o) {
  bool any = false;
  for (const auto& w : st.l.wheels)
    any = any || driven_on_ground(w);
  if (st.l.tipped || !any) return -st.weight;
  if (o.equilibrium == Equilibrium::common) {
    return find_peak([&](double i) { return net_pull(st, i); }, 0.0, o.slip_limit).value;
  }
  const auto need = local_needs(st);
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < st.l.wheels.size(); ++k) {
    const auto& w = st.l.wheels[k];
    if (!driven_on_ground(w)) continue;
    const double best = find_peak(
                            [&](double i) {
                              const auto r = at(st.v, st.s, w, i);
                              return r.immobilised ? -st.weight : r.forces.drawbar_pull;
                            },
                            0.0, o.slip_limit)
                            .value;
    margin = std::min(margin, best - need[k]);
  }
  return margin;
}

void fill(ElementResult& e, const WongReeceResult& r, double slip, double radius, double speed) {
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

}  // namespace

double operating_margin_wong_reece(const Vehicle& v, const SoilModel& soil,
                                   const PerformanceOptions& o) {
  return margin_of(setting(v, soil, o), o);
}

VehiclePerformance evaluate_vehicle_wong_reece(const Vehicle& v, const SoilModel& soil,
                                               const PerformanceOptions& o) {
  const Setting st = setting(v, soil, o);
  const WongReeceSoil& s = st.s;
  const Layout& l = st.l;
  VehiclePerformance p;
  p.weight = st.weight;
  p.slope = o.slope;
  p.tipped = l.tipped;
  const double radius = 0.5 * v.wheels->diameter + v.wheels->grousers.height;
  OperatingPoint& op = p.operating_point;
  op.forced = o.slip.has_value();

  // Common slip: the driven wheels' drawbar pulls balance the slope, the other resistance and
  // the towed wheels, at the smallest slip up to the peak of the pull at or below the limit.
  // Driven wheels may brake (negative slip) on a descent-like balance.
  const std::function<double(double)> f = [&](double i) { return net_pull(st, i); };
  const Peak common_peak = find_peak(f, 0.0, o.slip_limit);
  // The margin (margin_of), whose common-equilibrium form is this peak, computed once.
  const bool any_driven = std::any_of(l.wheels.begin(), l.wheels.end(), driven_on_ground);
  const double margin = o.equilibrium == Equilibrium::local ? margin_of(st, o)
                        : (l.tipped || !any_driven)         ? -st.weight
                                                            : common_peak.value;
  op.feasible = margin >= 0.0;
  op.common_slip_feasible = !l.tipped && common_peak.value >= 0.0;
  if (op.common_slip_feasible) op.common_slip = balance_slip(f, common_peak);
  std::vector<double> slips(l.wheels.size(), 0.0);
  const auto need = local_needs(st);
  double slip_needed = 0.0;
  bool beyond_one = false;
  for (std::size_t k = 0; k < l.wheels.size(); ++k) {
    const auto& w = l.wheels[k];
    if (!driven_on_ground(w)) continue;
    if (o.slip) {
      slips[k] = *o.slip;
    } else if (o.equilibrium == Equilibrium::common) {
      slips[k] = op.common_slip_feasible ? op.common_slip : 1.0;
    } else {
      const std::function<double(double)> g = [&](double i) {
        const auto r = at(v, s, w, i);
        return (r.immobilised ? -st.weight : r.forces.drawbar_pull) - need[k];
      };
      const Peak peak = find_peak(g, 0.0, o.slip_limit);
      if (peak.value >= 0.0) {
        slips[k] = balance_slip(g, peak);
        continue;
      }
      op.shortfall += -peak.value;
      slips[k] = 1.0;
      const Peak beyond = find_peak(g, o.slip_limit, 1.0);
      if (beyond.value >= 0.0) {
        slip_needed =
            std::max(slip_needed,
                     find_root(g, o.slip_limit, beyond.x, peak.value, beyond.value, 40, 80).value);
      } else {
        beyond_one = true;
      }
    }
  }
  if (o.equilibrium == Equilibrium::common && !op.common_slip_feasible && !l.tipped) {
    op.shortfall = -common_peak.value;
    const Peak beyond = find_peak(f, o.slip_limit, 1.0);
    if (beyond.value >= 0.0) {
      const double at_limit = f(o.slip_limit);
      slip_needed =
          at_limit >= 0.0
              ? o.slip_limit
              : find_root(f, o.slip_limit, beyond.x, at_limit, beyond.value, 40, 80).value;
    } else {
      beyond_one = true;
    }
  }
  if (!op.feasible && !beyond_one && slip_needed > 0.0) op.slip_needed = slip_needed;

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
    const auto r = w.slot.driven ? at(v, s, w, slips[k]) : st.towed[k];
    fill(e, r, w.slot.driven ? slips[k] : 0.0, radius, o.speed);
    if (!e.on_ground) e.large_sinkage = false;
    apply_clearance(v, e);
    if (e.driven && e.on_ground) {
      e.max_soil_thrust = at(v, s, w, o.slip_limit).forces.thrust;
      e.required_thrust = e.soil_thrust;
      max_torque = std::max(max_torque, e.torque);
    }
    p.immobilised = p.immobilised || e.immobilised;
    p.valid = p.valid && !e.large_sinkage;
    p.elements.push_back(e);
  }
  p.valid = p.valid && !p.immobilised && !p.tipped;
  if (p.immobilised) op.feasible = false;
  PerformanceTotals& t = p.totals;
  for (const auto& e : p.elements) {
    t.compaction_resistance += e.compaction_resistance;
    t.gravitational_resistance += e.gravitational_resistance;
    t.other_resistance += e.other_resistance;
    t.soil_thrust += e.soil_thrust;
  }
  t.drawbar_pull =
      t.soil_thrust - t.compaction_resistance - t.gravitational_resistance - t.other_resistance;
  t.drawbar_pull_to_weight = t.drawbar_pull / p.weight;
  t.max_drawbar_pull = common_peak.value;
  t.max_drawbar_pull_to_weight = t.max_drawbar_pull / p.weight;
  op.net_force = t.drawbar_pull;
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
  if (s.coefficients_assumed) {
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
