#include "terramech/models/lateral_force.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <numbers>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/numerics/root.hpp"
#include "terramech/units/angle.hpp"

namespace terramech {
namespace {

double signed_saturation(double tau_max, double j, double k) {
  const double t = tau_max * (1.0 - std::exp(-std::abs(j) / k));
  return j < 0.0 ? -t : t;
}

}  // namespace

LateralForceSoil ishigami_2007_soil() {
  LateralForceSoil s;
  s.cohesion = 800.0;
  s.phi = 37.2 * units::kRadiansPerDegree;
  s.destructive_angle = 26.4 * units::kRadiansPerDegree;
  s.k_c = 1.37e3;
  s.k_phi = 8.14e5;
  s.n = 1.0;
  s.a0 = 0.40;
  s.a1 = 0.15;
  s.density = 1.6e3;
  s.gravity = 9.81;
  return s;
}

LateralForces lateral_forces_at(const LateralForceSoil& s, double radius, double width, double slip,
                                double beta, double theta_f, double tolerance) {
  const double theta_m = (s.a0 + s.a1 * slip) * theta_f;
  const double k_bekker = s.k_c / width + s.k_phi;
  const double cos_f = std::cos(theta_f);
  const double sin_f = std::sin(theta_f);
  const double tan_phi = std::tan(s.phi);
  const double k_x = s.k_x0 + s.k_x1 * std::abs(beta);
  const double k_y = s.k_y0 + s.k_y1 * std::abs(beta);
  const double tan_beta = std::tan(beta);
  const double cot_x = 1.0 / std::tan(s.destructive_angle);
  const double d1 = cot_x + std::tan(s.destructive_angle + s.phi);
  const double d2 = cot_x + cot_x * cot_x * tan_phi;  // cot^2 X_c / cot phi
  const double side = beta > 0.0 ? -1.0 : beta < 0.0 ? 1.0 : 0.0;

  const auto sigma = [&](double t) {
    // Behind theta_m the front distribution is mirrored onto (0, theta_m).
    const double e = t >= theta_m ? t : theta_f - t / theta_m * (theta_f - theta_m);
    const double d = std::max(0.0, std::cos(e) - cos_f);
    return k_bekker * std::pow(radius * d, s.n);
  };
  struct Integrand {
    double x = 0, z = 0, y = 0, torque = 0, bulldozing = 0;
  };
  const auto at = [&](double t) {
    const double sg = sigma(t);
    const double tau_max = s.cohesion + sg * tan_phi;
    const double j_x = radius * (theta_f - t - (1.0 - slip) * (sin_f - std::sin(t)));
    const double j_y = -radius * (1.0 - slip) * (theta_f - t) * tan_beta;
    const double tau_x = signed_saturation(tau_max, j_x, k_x);
    const double tau_y = signed_saturation(tau_max, j_y, k_y);
    const double h = radius * std::max(0.0, std::cos(t) - cos_f);
    const double r_b = d1 * (s.cohesion * h + 0.5 * d2 * s.density * s.gravity * h * h);
    Integrand v;
    v.x = radius * width * (tau_x * std::cos(t) - sg * std::sin(t));
    v.z = radius * width * (tau_x * std::sin(t) + sg * std::cos(t));
    v.bulldozing = r_b * (radius - h * std::cos(t));
    v.y = radius * width * tau_y + side * v.bulldozing;
    v.torque = radius * radius * width * tau_x;
    return v;
  };
  using Rule = boost::math::quadrature::gauss_kronrod<double, 31>;
  LateralForces f;
  for (const auto& [a, b] : {std::pair{0.0, theta_m}, std::pair{theta_m, theta_f}}) {
    if (!(b > a)) continue;
    f.longitudinal += Rule::integrate([&](double t) { return at(t).x; }, a, b, 8, tolerance);
    f.vertical += Rule::integrate([&](double t) { return at(t).z; }, a, b, 8, tolerance);
    f.lateral += Rule::integrate([&](double t) { return at(t).y; }, a, b, 8, tolerance);
    f.torque += Rule::integrate([&](double t) { return at(t).torque; }, a, b, 8, tolerance);
    if (side != 0.0) {
      f.side_bulldozing +=
          Rule::integrate([&](double t) { return at(t).bulldozing; }, a, b, 8, tolerance);
    }
  }
  f.entry_angle = theta_f;
  f.sinkage = radius * (1.0 - cos_f);
  return f;
}

LateralForces lateral_forces(const LateralForceSoil& s, double radius, double width, double load,
                             double slip, double beta, double tolerance) {
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(radius) || !positive(width) || !positive(load)) {
    throw InputError("slip-angle wheel: radius, width and load must be positive, got " +
                     format_number(radius) + " m, " + format_number(width) + " m, " +
                     format_number(load) + " N");
  }
  if (!(slip >= 0.0 && slip < 1.0)) {
    throw InputError("slip-angle wheel: slip must be in [0, 1), got " + format_number(slip));
  }
  if (!(std::abs(beta) < 0.5 * std::numbers::pi)) {
    throw InputError("slip-angle wheel: slip angle must be in (-90, 90) deg, got " +
                     format_number(beta / units::kRadiansPerDegree) + " deg");
  }
  const auto residual = [&](double t) {
    return lateral_forces_at(s, radius, width, slip, beta, t, tolerance).vertical - load;
  };
  constexpr double kLow = 1e-9;
  constexpr double kHigh = 0.5 * std::numbers::pi;
  const double high = residual(kHigh);
  if (!(high > 0.0)) {
    LateralForces f = lateral_forces_at(s, radius, width, slip, beta, kHigh, tolerance);
    f.immobilised = true;
    return f;
  }
  const auto root = find_root(residual, kLow, kHigh, -load, high, 40, 200);
  return lateral_forces_at(s, radius, width, slip, beta, root.value, tolerance);
}

LateralForceSoil make_lateral_force_soil(const Soil& s, double gravity) {
  LateralForceSoil l;
  l.k_c = s.bekker.k_c;
  l.k_phi = s.bekker.k_phi;
  l.n = s.bekker.n;
  l.cohesion = s.shear.cohesion;
  l.phi = s.shear.friction_angle;
  l.density = s.density;
  l.gravity = gravity;
  l.destructive_angle = 0.25 * std::numbers::pi - 0.5 * s.shear.friction_angle;
  if (s.wong_reece) {
    l.a0 = s.wong_reece->c1;
    l.a1 = s.wong_reece->c2;
  }
  l.k_x0 = l.k_y0 = s.shear.shear_deformation_modulus;
  l.k_x1 = l.k_y1 = 0.0;
  if (s.lateral) {
    l.k_y0 = s.lateral->k_y0;
    l.k_y1 = s.lateral->k_y1;
  }
  return l;
}

}  // namespace terramech
