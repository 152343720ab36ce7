#pragma once
/// @file lateral_force.hpp
/// A rigid wheel under a slip angle: the Ishigami et al. (2007, J. Field Robotics 24(3))
/// extension of the Wong-Reece stress integrals with a lateral shear stress and the side face's
/// bulldozing, in the form of models.md (reference) section 13 (read from public code that
/// cites the paper). RPAT's "later wheel sliding" future work: side slopes and skid turns.
///
/// With slip angle `beta = atan(v_y / v_x)`, slip `s`, entry angle `theta_f`, `theta_m =
/// (a0 + a1 s) theta_f` and no rebound (rear angle 0):
/// - normal stress: Wong-Reece, `(k_c/b + k_phi) r^n (cos t - cos theta_f)^n` ahead of theta_m and
///   the mirrored form behind it;
/// - shear displacements `j_x = r [theta_f - t - (1 - s)(sin theta_f - sin t)]`,
///   `j_y = -r (1 - s)(theta_f - t) tan beta`;
/// - shear stresses `tau_x,y = (c + sigma tan phi)(1 - exp(-|j_x,y| / k_x,y))`, each with the sign
///   of its displacement;
/// - side bulldozing per unit depth `R_b(h) = D1 (c h + D2 rho g h^2 / 2)`, `h = r (cos t -
///   cos theta_f)`, `D1 = cot X_c + tan(X_c + phi)`, `D2 = cot X_c + cot^2 X_c / cot phi`,
///   opposing the lateral velocity;
/// - `F_x = r b Int(tau_x cos - sigma sin)`, `F_z = r b Int(tau_x sin + sigma cos)`,
///   `F_y = Int[r b tau_y - sign(beta) R_b(h)(r - h cos t)]`, `T = r^2 b Int(tau_x)`.

#include <cmath>

#include "terramech/soil/soil.hpp"

namespace terramech {

/// The soil and wheel-soil parameters of the model. SI units.
struct LateralForceSoil {
  double k_c = 0.0;                ///< [N/m^(n+1)]
  double k_phi = 0.0;              ///< [N/m^(n+2)]
  double n = 1.0;                  ///< [-]
  double cohesion = 0.0;           ///< c [Pa]
  double phi = 0.0;                ///< internal friction angle [rad]
  double density = 1600.0;         ///< rho [kg/m^3]
  double gravity = 9.81;           ///< g [m/s^2]
  double destructive_angle = 0.0;  ///< X_c [rad], about 45 deg - phi/2
  double a0 = 0.4;                 ///< theta_m = (a0 + a1 s) theta_f [-]
  double a1 = 0.15;                ///< [-]
  /// Shear deformation moduli against the slip angle beta [rad]: k = k0 + k1 beta [m].
  double k_x0 = 0.036, k_x1 = 0.043;
  double k_y0 = 0.013, k_y1 = 0.020;
};

/// The slip-angle wheel's soil for a soil file under `gravity` [m/s^2] (docs/traverse.md, "Side
/// slopes"): Bekker moduli and exponent, cohesion, friction
/// angle and density as given; `theta_m = (c1 + c2 s) theta_f` from the soil's wong_reece
/// section (else Ishigami's a0 = 0.4, a1 = 0.15); the longitudinal modulus `k_x = K` (the
/// file's K, with no slip-angle dependence, so that the pull and torque at a slip angle are
/// those at 0); the lateral modulus `k_y = k_y0 + k_y1 beta` from the file's `lateral` section,
/// else `k_y = K` (assumed: Ishigami's k_y(beta) is measured for Toyoura sand only); the
/// destructive angle `X_c = 45 deg - phi/2`.
[[nodiscard]] LateralForceSoil make_lateral_force_soil(const Soil& soil, double gravity);

/// Ishigami et al. (2007) Table I as quoted in models.md (reference): Toyoura sand, r = 0.09 m,
/// b = 0.11 m, W = 64.68 N with k_x = 0.043 beta + 0.036, k_y = 0.020 beta + 0.013.
[[nodiscard]] LateralForceSoil ishigami_2007_soil();

/// The forces on the wheel. [N], [N m], angles [rad].
struct LateralForces {
  double longitudinal = 0.0;     ///< F_x, the drawbar pull [N]
  double lateral = 0.0;          ///< F_y, against the lateral velocity for beta > 0 it is < 0 [N]
  double vertical = 0.0;         ///< F_z [N]
  double torque = 0.0;           ///< T [N m]
  double side_bulldozing = 0.0;  ///< the side face's share of |F_y| [N]
  double entry_angle = 0.0;      ///< theta_f [rad]
  double sinkage = 0.0;          ///< r (1 - cos theta_f) [m]
  bool immobilised = false;      ///< the load needs theta_f beyond 90 deg
};

/// The integrals at a given entry angle `theta_f` [rad], slip `slip` in [0, 1) (driven) and slip
/// angle `beta` in (-90, 90) deg [rad], for a wheel of radius `radius` and width `width` [m],
/// each integral by adaptive Gauss-Kronrod (31 points) to the relative `tolerance`.
[[nodiscard]] LateralForces lateral_forces_at(const LateralForceSoil& soil, double radius,
                                              double width, double slip, double beta,
                                              double theta_f, double tolerance = 1e-11);

/// The forces with the entry angle solved from the vertical load `load` [N] (TOMS 748 on
/// (0, 90 deg]; immobilised when even 90 deg does not carry it).
/// @throws InputError for a radius, width or load that is not positive, a slip outside [0, 1) or
///   a slip angle outside (-90, 90) deg
[[nodiscard]] LateralForces lateral_forces(const LateralForceSoil& soil, double radius,
                                           double width, double load, double slip, double beta,
                                           double tolerance = 1e-11);

}  // namespace terramech
