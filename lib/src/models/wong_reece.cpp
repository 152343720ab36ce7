#include "terramech/models/wong_reece.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace terramech {
namespace {

constexpr int kNodes = 16;      // Gauss-Legendre order on each side of theta_m
constexpr double kPower = 4.0;  // theta_1 - t = (theta_1 - theta_m) s^4

struct Setup {
  double r, b, slip;
  double cohesion;  // c g_c [Pa]
  double tan_phi;   // tan(phi) g_phi [-]
  double n;         // effective exponent
  double k_rn;      // k r^n: sigma = k r^n (cos t - cos theta_1)^n
  double ratio;     // v / (r omega): driven 1 - i, braked 1/(1 + i); infinite when locked
  bool locked;
  WongReeceAngles a;
  double sin1;
  double cos1;
};

Setup setup(const WongReeceSoil& s, double radius, double width, double slip, double theta_1,
            GrouserGain gain) {
  Setup u;
  u.cohesion = s.cohesion * gain.cohesion;
  u.tan_phi = s.tan_phi * gain.friction;
  u.r = radius;
  u.b = width;
  u.slip = slip;
  u.n = s.n0 + s.n1 * std::abs(slip);
  const double k = s.reece_form ? (s.reece.a + s.reece.b * width) / std::pow(width, u.n)
                                : s.k_c / width + s.k_phi;
  u.k_rn = k * std::pow(radius, u.n);
  u.locked = slip <= -1.0;
  u.ratio = slip >= 0.0 ? 1.0 - slip : (u.locked ? 0.0 : 1.0 / (1.0 + slip));
  u.a = wong_reece_angles(s, theta_1, slip);
  u.sin1 = std::sin(theta_1);
  u.cos1 = std::cos(theta_1);
  return u;
}

// cos(theta_1 - d) - cos(theta_1) for a small d (at most 1e-3) without cancellation and
// without a trigonometric call: sin(theta_1) sin(d) - cos(theta_1) (1 - cos(d)), the sine and
// versine by their Taylor series to d^5 and d^6 (the next terms are below 2e-22 relative at
// d = 1e-3).
// The second term is at most half the first (d <= theta_1 - theta_m <= theta_1).
double small_gap(const Setup& u, double d) {
  const double d2 = d * d;
  const double sin_d = d * (1.0 - d2 / 6.0 * (1.0 - d2 / 20.0));
  const double versine = 0.5 * d2 * (1.0 - d2 / 12.0 * (1.0 - d2 / 30.0));
  return u.sin1 * sin_d - u.cos1 * versine;
}

// Normal stress at distance `d` = theta_1 - theta_e before the entry angle, from
// cos(theta_e) - cos(theta_1): directly from `cos_e` when d is not small, else small_gap.
double sigma_at(const Setup& u, double d, double cos_e) {
  const double gap = d > 1e-3 ? cos_e - u.cos1 : small_gap(u, d);
  return gap > 0.0 ? u.k_rn * std::pow(gap, u.n) : 0.0;
}

double sigma_at(const Setup& u, double d) {
  if (!(d > 1e-3)) return sigma_at(u, d, 0.0);  // cos_e unused
  return sigma_at(u, d, std::cos(u.a.theta_1 - d));
}

// Shear stress at angle t (with sin t given) under normal stress sigma.
double tau_at(const WongReeceSoil& s, const Setup& u, double t, double sin_t, double sigma) {
  const double strength = u.cohesion + sigma * u.tan_phi;
  if (u.locked) {
    // A locked wheel slides: full shear, opposing motion, wherever it has slid at all.
    return t < u.a.theta_1 ? -strength : 0.0;
  }
  const double j = u.r * ((u.a.theta_1 - t) - u.ratio * (u.sin1 - sin_t));
  const double mobilised = -std::expm1(-std::abs(j) / s.shear_modulus);
  return (j >= 0.0 ? 1.0 : -1.0) * strength * mobilised;
}

double tau_at(const WongReeceSoil& s, const Setup& u, double t, double sigma) {
  return tau_at(s, u, t, std::sin(t), sigma);
}

struct Sums {
  double sc = 0, ts = 0, tc = 0, ss = 0, t = 0;  // sigma cos, tau sin, tau cos, sigma sin, tau
  void add(double w, double c, double sn, double sigma, double tau) {
    sc += w * sigma * c;
    ts += w * tau * sn;
    tc += w * tau * c;
    ss += w * sigma * sn;
    t += w * tau;
  }
};

WongReeceForces to_forces(const Setup& u, const Sums& sum) {
  const double rb = u.r * u.b;
  return {rb * (sum.sc + sum.ts), rb * (sum.tc - sum.ss), u.r * rb * sum.t, rb * sum.tc,
          rb * sum.ss};
}

}  // namespace

WongReeceSoil make_wong_reece_soil(const Soil& soil, double gravity,
                                   std::optional<double> n1_override) {
  WongReeceSoil s;
  s.cohesion = soil.shear.cohesion;
  s.tan_phi = std::tan(soil.shear.friction_angle);
  s.shear_modulus = soil.shear.shear_deformation_modulus;
  if (soil.reece) {
    s.reece_form = true;
    s.n0 = soil.reece->n;
    s.reece = reece_coefficients(*soil.reece, soil.shear.cohesion, unit_weight(soil, gravity));
  } else {
    s.n0 = soil.bekker.n;
    s.k_c = soil.bekker.k_c;
    s.k_phi = soil.bekker.k_phi;
  }
  s.n1 = n1_override ? *n1_override : (soil.slip_sinkage ? soil.slip_sinkage->n1 : 0.0);
  s.coefficients_assumed = !soil.wong_reece.has_value();
  if (soil.wong_reece) s.coefficients = *soil.wong_reece;
  return s;
}

WongReeceAngles wong_reece_angles(const WongReeceSoil& s, double theta_1, double slip) {
  WongReeceAngles a;
  a.theta_1 = theta_1;
  a.theta_2 = -s.coefficients.rebound * theta_1;
  const double fraction = std::clamp(s.coefficients.c1 + s.coefficients.c2 * slip, 0.0, 1.0);
  a.theta_m = std::clamp(fraction * theta_1, a.theta_2, theta_1);
  return a;
}

namespace {

// The angle in (lo, hi) where the shear displacement changes sign, if it does (braked
// wheels): j is smooth, so a sign change between the ends brackets it.
std::optional<double> shear_reversal(const Setup& u, double lo, double hi) {
  if (u.locked || u.slip >= 0.0) return std::nullopt;
  auto j = [&](double t) { return (u.a.theta_1 - t) - u.ratio * (u.sin1 - std::sin(t)); };
  // Near theta_1, j ~ (theta_1 - t)(1 - ratio cos theta_1).
  const double near_end = 1.0 - u.ratio * std::cos(u.a.theta_1);
  const double at_lo = j(lo);
  if (at_lo == 0.0 || near_end == 0.0 || (at_lo > 0.0) == (near_end > 0.0)) return std::nullopt;
  const double top = hi - 1e-9 * (hi - lo);
  const double at_top = j(top);
  if ((at_lo > 0.0) == (at_top > 0.0)) return std::nullopt;
  return find_root(j, lo, top, at_lo, at_top, 52, 100).value;
}

// Adds Int over [a, b] by Gauss-Legendre, with the substitution (distance from the anchor end)
// ~ s^4 when sigma vanishes like (distance)^n at that end.
void add_interval(const WongReeceSoil& s, const Setup& u, Sums& sum, double a, double b, bool front,
                  bool anchor_at_b, bool anchor_at_a) {
  if (!(b > a)) return;
  const auto& rule = GaussLegendre01<kNodes>::get();
  const double len = b - a;
  for (int i = 0; i < kNodes; ++i) {
    const double x = rule.x[static_cast<std::size_t>(i)];
    const double w = rule.w[static_cast<std::size_t>(i)];
    double t = 0.0;
    double jac = len;
    double dist = 0.0;  // distance from the end where sigma vanishes
    if (anchor_at_b || anchor_at_a) {
      const double x3 = x * x * x;
      jac = len * kPower * x3;
      dist = len * x3 * x;
      t = anchor_at_b ? b - dist : a + dist;
    } else {
      t = a + len * x;
    }
    const double from_end =
        front ? (anchor_at_b ? dist : u.a.theta_1 - t) : (anchor_at_a ? dist : t - u.a.theta_2);
    const double st = std::sin(t);
    const double ct = std::cos(t);
    double sigma = 0.0;
    if (front) {
      sigma = sigma_at(u, from_end, ct);
    } else {
      const double span = u.a.theta_m - u.a.theta_2;
      const double d = span > 0.0 ? (u.a.theta_1 - u.a.theta_m) * from_end / span : 0.0;
      sigma = sigma_at(u, d);
    }
    sum.add(w * jac, ct, st, sigma, tau_at(s, u, t, st, sigma));
  }
}

// Integrates one region, split where the shear reverses.
void add_region(const WongReeceSoil& s, const Setup& u, Sums& sum, double a, double b, bool front) {
  const auto reversal = shear_reversal(u, a, b);
  if (!reversal) {
    add_interval(s, u, sum, a, b, front, front, !front);
    return;
  }
  add_interval(s, u, sum, a, *reversal, front, false, !front);
  add_interval(s, u, sum, *reversal, b, front, front, false);
}

}  // namespace

WongReeceForces wong_reece_forces(const WongReeceSoil& s, double radius, double width, double slip,
                                  double theta_1, GrouserGain gain) {
  const Setup u = setup(s, radius, width, slip, theta_1, gain);
  Sums sum;
  add_region(s, u, sum, u.a.theta_m, u.a.theta_1, true);
  add_region(s, u, sum, u.a.theta_2, u.a.theta_m, false);
  return to_forces(u, sum);
}

WongReeceForces wong_reece_forces_reference(const WongReeceSoil& s, double radius, double width,
                                            double slip, double theta_1, double tolerance,
                                            GrouserGain gain) {
  const Setup u = setup(s, radius, width, slip, theta_1, gain);
  const double t1 = u.a.theta_1;
  const double tm = u.a.theta_m;
  const double t2 = u.a.theta_2;
  auto integrate = [&](auto&& part) {
    double total = 0.0;
    if (t1 > tm) {
      total += reference_integral(
          [&](double t, double tc) {
            const double d = tc > 0.0 ? tc : t1 - t;  // distance to theta_1, accurate near it
            const double sigma = sigma_at(u, d);
            return part(t, sigma, tau_at(s, u, t, sigma));
          },
          tm, t1, tolerance);
    }
    if (tm > t2) {
      total += reference_integral(
          [&](double t, double tc) {
            const double from_t2 = tc < 0.0 ? -tc : t - t2;
            const double d = (t1 - tm) * from_t2 / (tm - t2);
            const double sigma = sigma_at(u, d);
            return part(t, sigma, tau_at(s, u, t, sigma));
          },
          t2, tm, tolerance);
    }
    return total;
  };
  Sums sum;
  sum.sc = integrate([](double t, double sg, double) { return sg * std::cos(t); });
  sum.ts = integrate([](double t, double, double ta) { return ta * std::sin(t); });
  sum.tc = integrate([](double t, double, double ta) { return ta * std::cos(t); });
  sum.ss = integrate([](double t, double sg, double) { return sg * std::sin(t); });
  sum.t = integrate([](double, double, double ta) { return ta; });
  return to_forces(u, sum);
}

WongReeceResult evaluate_wong_reece_wheel(const WongReeceSoil& s, double diameter, double width,
                                          const Grousers& grousers, double load, double slip,
                                          bool reference) {
  WongReeceResult r;
  r.load = load;
  const double radius = effective_radius(diameter, grousers.height);
  const GrouserGain gain = grouser_gain(grousers.height, width);
  // The evaluated entry angle whose vertical force is nearest the load, kept with its forces:
  // the root's forces are those of the last bracket's better end, not one integral more.
  double best_theta = 0.0;
  WongReeceForces best;
  double best_miss = std::numeric_limits<double>::infinity();
  auto forces = [&](double theta_1) {
    ++r.iterations;
    const WongReeceForces f =
        reference ? wong_reece_forces_reference(s, radius, width, slip, theta_1, 1e-13, gain)
                  : wong_reece_forces(s, radius, width, slip, theta_1, gain);
    if (std::abs(f.vertical - load) < best_miss) {
      best_miss = std::abs(f.vertical - load);
      best_theta = theta_1;
      best = f;
    }
    return f;
  };
  auto residual = [&](double theta_1) { return forces(theta_1).vertical - load; };
  constexpr double kLow = 1e-9;
  constexpr double kHigh = 0.5 * std::numbers::pi;
  // The bracket, narrowed before the solve: the vertical force grows about as theta_1^(2n + 1)
  // (Bekker's static sinkage, docs/models.md), so a guess scaled by that power law from one
  // evaluated angle, then by the power through the last two, brackets the root in two or three
  // integrals instead of the solve's halving down from [0, pi/2].
  double lo = kLow, f_lo = -load;  // W = 0 with no contact
  double hi = kHigh, f_hi = std::numeric_limits<double>::quiet_NaN();
  {
    double power = 2.0 * (s.n0 + s.n1 * std::abs(slip)) + 1.0;
    double t = 0.35, w_t = 0.0;
    double t_prev = 0.0, w_prev = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double f = residual(t);
      if (!std::isfinite(f)) break;  // the solve from the bracket so far decides
      if (f > 0.0) {
        hi = t;
        f_hi = f;
      } else {
        lo = t;
        f_lo = f;
      }
      if (lo > kLow && !std::isnan(f_hi)) break;  // bracketed
      w_t = f + load;
      if (!(w_t > 0.0)) break;
      if (k > 0 && w_prev > 0.0 && w_t != w_prev) {
        const double p = std::log(w_t / w_prev) / std::log(t / t_prev);
        if (std::isfinite(p) && p > 0.5) power = p;
      }
      t_prev = t;
      w_prev = w_t;
      // The next guess, a little beyond the power law's so that it brackets, inside (lo, hi).
      const double next = t * std::pow(load / w_t, 1.0 / power) * (f > 0.0 ? 0.98 : 1.02);
      t = std::clamp(next, lo + 0.01 * (hi - lo), hi - 0.01 * (hi - lo));
    }
  }
  if (std::isnan(f_hi)) {
    f_hi = residual(kHigh);
    hi = kHigh;
  }
  if (!(f_hi > 0.0)) {
    r.immobilised = true;
    r.large_sinkage = true;
    r.sinkage = radius;
    r.angles = wong_reece_angles(s, kHigh, slip);
    return r;
  }
  const auto root = find_root(residual, lo, hi, f_lo, f_hi, 40, 200);
  r.converged = root.converged;
  const double theta_1 = root.converged ? best_theta : root.value;
  r.angles = wong_reece_angles(s, theta_1, slip);
  r.forces = root.converged ? best : forces(theta_1);
  r.sinkage = radius * (1.0 - std::cos(theta_1));
  r.vertical_force_residual = std::abs(r.forces.vertical - load) / load;
  r.large_sinkage = wong_reece_large_sinkage(r.sinkage, 2.0 * radius);
  if (slip >= 0.0 && r.forces.torque > 0.0 && r.forces.drawbar_pull >= 0.0) {
    r.tractive_efficiency = r.forces.drawbar_pull * (1.0 - slip) * radius / r.forces.torque;
  }
  return r;
}

std::vector<RimStress> wong_reece_rim_stresses(const WongReeceSoil& s, double diameter,
                                               double width, const Grousers& grousers, double slip,
                                               double theta_1, int per_side) {
  const double radius = effective_radius(diameter, grousers.height);
  const Setup u = setup(s, radius, width, slip, theta_1, grouser_gain(grousers.height, width));
  const double t1 = u.a.theta_1, tm = u.a.theta_m, t2 = u.a.theta_2;
  const int n = std::max(per_side, 2) - 1;  // intervals on each side
  std::vector<RimStress> out;
  out.reserve(static_cast<std::size_t>(2 * n + 1));
  const auto put = [&](double t, double d) {
    const double sigma = sigma_at(u, d);
    out.push_back({t, sigma, tau_at(s, u, t, sigma)});
  };
  // Behind theta_m: the angle t maps to the distance d before theta_1 as in the integrals.
  for (int k = 0; k < n && tm > t2; ++k) {
    const double f = static_cast<double>(k) / static_cast<double>(n);
    const double t = t2 + f * (tm - t2);
    put(t, (t1 - tm) * (t - t2) / (tm - t2));
  }
  for (int k = 0; k <= n; ++k) {
    const double f = static_cast<double>(k) / static_cast<double>(n);
    const double d = (1.0 - f) * (t1 - tm);  // theta_m to theta_1
    put(t1 - d, d);
  }
  return out;
}

}  // namespace terramech
