#pragma once
/// @file pressure_sinkage.hpp
/// Pressure-sinkage relations of a plate (Bekker 1956; Reece 1965), docs/models.md section 1.

#include <cmath>
#include <string>

#include "terramech/io/format.hpp"
#include "terramech/soil/soil.hpp"

namespace terramech {

/// Bekker's modulus `k = k_c/b + k_phi` [N/m^(n+2)] for a plate of smaller dimension `b` [m].
[[nodiscard]] inline double bekker_modulus(const BekkerModuli& s, double b) {
  return s.k_c / b + s.k_phi;
}

/// Bekker pressure `p = (k_c/b + k_phi) z^n` [Pa] under a plate of smaller dimension (or radius
/// of a round plate) `b` [m] at sinkage `z` [m].
[[nodiscard]] inline double bekker_pressure(const BekkerModuli& s, double b, double z) {
  return bekker_modulus(s, b) * std::pow(z, s.n);
}

/// Sinkage `z = (p / (k_c/b + k_phi))^(1/n)` [m] of a plate of smaller dimension `b` [m] under
/// the pressure `p` [Pa]; the inverse of bekker_pressure.
[[nodiscard]] inline double bekker_plate_sinkage(const BekkerModuli& s, double b, double p) {
  return std::pow(p / bekker_modulus(s, b), 1.0 / s.n);
}

/// The Reece form written as `p = (A + B b)(z/b)^n`: `A = c k_c'` or `k_1` [Pa], and
/// `B = gamma k_phi'` or `k_2` [N/m^3].
struct ReeceCoefficients {
  double a = 0.0;  ///< [Pa]
  double b = 0.0;  ///< [N/m^3]
};

/// The coefficients of the Reece form for a soil of cohesion `cohesion` [Pa] and unit weight
/// `unit_weight` [N/m^3]; moduli given as k_1, k_2 are used as they are.
[[nodiscard]] inline ReeceCoefficients reece_coefficients(const ReeceModuli& r, double cohesion,
                                                          double unit_weight) {
  if (r.k_1 && r.k_2) return {*r.k_1, *r.k_2};
  return {cohesion * r.k_c_prime.value_or(0.0), unit_weight * r.k_phi_prime.value_or(0.0)};
}

/// Reece pressure `p = (c k_c' + gamma b k_phi') (z/b)^n` [Pa] under a plate of width `b` [m] at
/// sinkage `z` [m].
[[nodiscard]] inline double reece_pressure(const ReeceModuli& r, const ReeceCoefficients& k,
                                           double b, double z) {
  return (k.a + k.b * b) * std::pow(z / b, r.n);
}

/// Sinkage `z = b (p / (A + B b))^(1/n)` [m] of a plate of width `b` [m] under pressure `p`
/// [Pa] in the Reece form; the inverse of reece_pressure.
[[nodiscard]] inline double reece_plate_sinkage(const ReeceModuli& r, const ReeceCoefficients& k,
                                                double b, double p) {
  return b * std::pow(p / (k.a + k.b * b), 1.0 / r.n);
}

/// Whether Bekker moduli derived for one width (`BekkerModuli::width`) are used at another:
/// true when `width` [m] differs from it by more than 1 %.
[[nodiscard]] inline bool moduli_width_mismatch(const BekkerModuli& s, double width) {
  return s.width && std::abs(width - *s.width) > 0.01 * *s.width;
}

/// The warning for moduli_width_mismatch, naming both widths [m].
[[nodiscard]] inline std::string moduli_width_warning(const BekkerModuli& s, double width) {
  return "the soil's Bekker moduli are an equivalent for a width of " +
         format_number(s.width.value_or(0.0), 4) + " m only; this element is " +
         format_number(width, 4) +
         " m wide (the Wong-Reece wheel model reads the reece section instead)";
}

}  // namespace terramech
