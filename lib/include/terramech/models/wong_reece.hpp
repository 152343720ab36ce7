#pragma once
/// @file wong_reece.hpp
/// The Wong-Reece rigid wheel (Wong and Reece 1967; docs/models.md section 9): normal and shear
/// stresses integrated around the rim, the entry angle solved from the vertical load.

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "terramech/io/format.hpp"
#include "terramech/models/pressure_sinkage.hpp"
#include "terramech/models/thrust.hpp"
#include "terramech/numerics/quadrature.hpp"
#include "terramech/numerics/root.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// The soil as the Wong-Reece model uses it, on a body of given gravity.
struct WongReeceSoil {
  bool reece_form = false;      ///< true: k = (A + B b)/b^n (Reece); false: k_c/b + k_phi (Bekker)
  double n0 = 1.0;              ///< sinkage exponent at zero slip [-]
  double n1 = 0.0;              ///< slip-dependent exponent, n = n0 + n1 |i| (Ding et al.) [-]
  double k_c = 0.0;             ///< Bekker [N/m^(n+1)]
  double k_phi = 0.0;           ///< Bekker [N/m^(n+2)]
  ReeceCoefficients reece;      ///< A [Pa], B [N/m^3]
  double cohesion = 0.0;        ///< c [Pa]
  double tan_phi = 0.0;         ///< [-]
  double shear_modulus = 0.01;  ///< K [m]
  WongReeceCoefficients coefficients;  ///< c1, c2, rebound
  bool coefficients_assumed = false;   ///< the soil file has no wong_reece section
};

/// The model's soil: the `reece` section when the soil has one, else the Bekker moduli; the
/// soil's `wong_reece` coefficients, else c1 = 0.4, c2 = 0.3, rebound 0 (Wong and Reece 1967);
/// the soil's slip-sinkage `slip_sinkage.n1` (0 without it), unless `n1_override` [-] is given
/// (`wheel --n-slip`).
[[nodiscard]] WongReeceSoil make_wong_reece_soil(const Soil& soil, double gravity,
                                                 std::optional<double> n1_override = std::nullopt);

/// Force and moment integrals at one entry angle.
struct WongReeceForces {
  double vertical = 0.0;      ///< W = r b Int(sigma cos + tau sin) [N]
  double drawbar_pull = 0.0;  ///< DP = r b Int(tau cos - sigma sin) [N]
  double torque = 0.0;        ///< T = r^2 b Int(tau) [N m]
  double thrust = 0.0;        ///< r b Int(tau cos) [N]
  double resistance = 0.0;    ///< r b Int(sigma sin) [N]
};

/// Angles of the stress distribution [rad].
struct WongReeceAngles {
  double theta_1 = 0.0;  ///< entry
  double theta_m = 0.0;  ///< maximum normal stress, (c1 + c2 i) theta_1
  double theta_2 = 0.0;  ///< exit, -rebound theta_1 (behind the vertical)
};

/// The angles for an entry angle `theta_1` [rad] at slip `slip` [-].
[[nodiscard]] WongReeceAngles wong_reece_angles(const WongReeceSoil& s, double theta_1,
                                                double slip);

/// The integrals at entry angle `theta_1` [rad] for a wheel of radius `radius` [m] and width
/// `width` [m] at slip `slip` in [-1, 1] (driven `i = 1 - v/(r omega)`, braked
/// `i = r omega/v - 1`), by Gauss-Legendre on each side of theta_m after the substitution
/// `theta_1 - t ~ s^4` that removes the `(cos t - cos theta_1)^n` endpoint behaviour. The shear
/// strength is `c g_c + sigma tan(phi) g_phi` with the grouser gains `gain` (1 and 1: smooth).
[[nodiscard]] WongReeceForces wong_reece_forces(const WongReeceSoil& s, double radius, double width,
                                                double slip, double theta_1, GrouserGain gain = {});

/// The same integrals by adaptive tanh-sinh quadrature to `tolerance`, the reference the fast
/// rule is tested against.
[[nodiscard]] WongReeceForces wong_reece_forces_reference(const WongReeceSoil& s, double radius,
                                                          double width, double slip, double theta_1,
                                                          double tolerance = 1e-13,
                                                          GrouserGain gain = {});

/// The result at one load and slip. Forces [N], torque [N m], angles [rad], lengths [m].
struct WongReeceResult {
  bool immobilised = false;  ///< the soil cannot carry the load before the wheel sinks to r
  double sinkage = 0.0;      ///< r (1 - cos theta_1) [m]
  WongReeceAngles angles;
  WongReeceForces forces;
  double load = 0.0;                          ///< [N]
  double vertical_force_residual = 0.0;       ///< |W - load| / load [-]
  std::optional<double> tractive_efficiency;  ///< DP (1 - i) r / T for a driven wheel that
                                              ///< pulls (DP >= 0) [-]
  int iterations = 0;                         ///< evaluations of the integrals
  bool converged = false;
  /// Sinkage beyond a quarter of the (effective) diameter, entry angle above 60 deg: the
  /// project's validity limit for the stress integrals (docs/models.md section 9).
  bool large_sinkage = false;
  [[nodiscard]] bool valid() const { return !immobilised && !large_sinkage; }
};

/// The warning of an immobilised Wong-Reece wheel.
[[nodiscard]] inline std::string wong_reece_immobilised_warning() {
  return "immobilised: the soil cannot carry the load before the wheel sinks to its axle";
}

/// The warning of a Wong-Reece wheel sinking `sinkage` [m], beyond its validity.
[[nodiscard]] inline std::string wong_reece_large_sinkage_warning(double sinkage) {
  return "outside validity: sinkage " + format_number(sinkage) +
         " m exceeds D/4 (entry angle above 60 deg), where the soil pushed ahead of the rim is "
         "no longer small";
}

/// Human-readable warnings for a Wong-Reece wheel result (the `wheel` command's and
/// `compare`'s), empty when it is valid.
[[nodiscard]] inline std::vector<std::string> warnings(const WongReeceResult& r) {
  if (r.immobilised) return {wong_reece_immobilised_warning()};
  if (r.large_sinkage) return {wong_reece_large_sinkage_warning(r.sinkage)};
  return {};
}

/// The notes on a Wong-Reece soil that the `wheel` command and `compare` give with every
/// result: the assumed coefficients when the soil has no wong_reece section, and the form of
/// pressure-sinkage used.
[[nodiscard]] inline std::vector<std::string> soil_warnings(const WongReeceSoil& s) {
  std::vector<std::string> w;
  if (s.coefficients_assumed) {
    w.push_back(
        "the soil has no wong_reece section: c1 = 0.4, c2 = 0.3 and no rebound are assumed "
        "(Wong and Reece 1967)");
  }
  w.push_back(std::string("pressure-sinkage in the ") +
              (s.reece_form ? "Reece form (the soil's reece section)"
                            : "Bekker form (the soil has no reece section)"));
  return w;
}

/// The project's validity limit of the Wong-Reece wheel: sinkage above `D_eff/4` [m] for an
/// effective diameter `effective_diameter` [m] (entry angle above 60 deg), where the soil pushed
/// ahead of the rim, which the stress integrals leave out, is no longer small.
[[nodiscard]] inline bool wong_reece_large_sinkage(double sinkage, double effective_diameter) {
  return sinkage > 0.25 * effective_diameter;
}

/// Solves theta_1 from the vertical load `load` [N] by TOMS 748 on the proven bracket
/// (0, pi/2] (W = 0 at theta_1 = 0; no root when W(pi/2) < load, which is the immobilised
/// result), then evaluates drawbar pull and torque. With grousers the soil shears at the tip
/// radius `r + h` (Ishigami et al. 2007; Iagnemma and Dubowsky 2004) and the soil between the
/// grousers adds Bekker's grouser gains to the shear strength (grouser_gain, docs/models.md
/// section 9).
[[nodiscard]] WongReeceResult evaluate_wong_reece_wheel(const WongReeceSoil& s, double diameter,
                                                        double width, const Grousers& grousers,
                                                        double load, double slip,
                                                        bool reference = false);

/// The stresses at one angle on the rim.
struct RimStress {
  double angle = 0.0;   ///< theta from the downward vertical, positive ahead of it [rad]
  double normal = 0.0;  ///< sigma [Pa]
  double shear = 0.0;   ///< tau [Pa], positive where it drives the wheel forward
};

/// The normal and shear stress around the rim of the wheel that evaluate_wong_reece_wheel
/// solves (diameter `diameter` [m], width `width` [m], `grousers`, slip `slip` [-]) at its entry
/// angle `theta_1` [rad]: `per_side` >= 2 angles evenly spaced on each side of theta_m, from
/// the exit theta_2 to the entry theta_1 (theta_m once), so 2 per_side - 1 in all (per_side
/// when theta_m is at theta_2), in increasing angle. These are the integrands of wong_reece_forces:
/// sigma ahead of theta_m is `k r^n (cos theta - cos theta_1)^n`, behind it sigma at the angle
/// mapped linearly from [theta_2, theta_m] onto [theta_1, theta_m] (Wong and Reece 1967), and tau
/// is Janosi-Hanamoto on the shear displacement (docs/models.md section 9).
[[nodiscard]] std::vector<RimStress> wong_reece_rim_stresses(const WongReeceSoil& s,
                                                             double diameter, double width,
                                                             const Grousers& grousers, double slip,
                                                             double theta_1, int per_side = 61);

}  // namespace terramech
