#pragma once
/// @file thrust.hpp
/// Soil thrust: the Mohr-Coulomb limit, Bekker's grouser gain and the Janosi-Hanamoto slip
/// factor, docs/models.md section 5.

#include <cmath>
#include <numbers>
#include <utility>

#include "terramech/soil/soil.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// The Mohr-Coulomb limit of the thrust of one contact patch, `H_max = A c + W tan(phi)` [N],
/// for a patch of area `area` [m^2] carrying the normal load `load` [N] (Bekker 1956).
[[nodiscard]] inline double max_soil_thrust(const ShearStrength& s, double area, double load) {
  return area * s.cohesion + load * std::tan(s.friction_angle);
}

/// Bekker's grouser gains on the two parts of the shear strength (Bekker 1956, grousered
/// track): the soil between grousers of height `h` [m] shears as a block on its base and its
/// two sides, `c -> c (1 + 2h/b)`, and `sigma tan(phi) -> sigma tan(phi) (1 + 0.64 (h/b)
/// arccot(h/b))` for a patch of width `b` [m]. Both 1 at `h = 0`.
struct GrouserGain {
  double cohesion = 1.0;  ///< 1 + 2h/b [-]
  double friction = 1.0;  ///< 1 + 0.64 (h/b) arccot(h/b) [-]
};

/// The gains of grousers of height `h` [m] on a patch of width `b` [m].
[[nodiscard]] inline GrouserGain grouser_gain(double h, double b) {
  if (!(h > 0.0)) return {};
  const double r = h / b;
  return {1.0 + 2.0 * r, 1.0 + 0.64 * r * std::atan2(1.0, r)};  // atan2(1, r) = arccot(h/b)
}

/// The Mohr-Coulomb limit with grousers of height `h` [m] on a patch of width `b` [m]
/// (Bekker 1956, grousered track):
/// `H_max = A c (1 + 2h/b) + W tan(phi) (1 + 0.64 (h/b) arccot(h/b))` [N]. Equals
/// max_soil_thrust exactly at `h = 0`.
/// This form takes the cohesion `cohesion` [Pa] and `tan_phi` = tan(phi), for callers that
/// keep tan(phi) with the soil.
[[nodiscard]] inline double max_soil_thrust(double cohesion, double tan_phi, double area,
                                            double load, double b, double h) {
  if (!(h > 0.0)) return area * cohesion + load * tan_phi;
  const GrouserGain g = grouser_gain(h, b);
  return area * cohesion * g.cohesion + load * tan_phi * g.friction;
}

/// The same for a soil's shear strength `s`.
[[nodiscard]] inline double max_soil_thrust(const ShearStrength& s, double area, double load,
                                            double b, double h) {
  return max_soil_thrust(s.cohesion, std::tan(s.friction_angle), area, load, b, h);
}

/// The Janosi-Hanamoto slip factor of a contact of length `l` [m] under uniform pressure at
/// slip `i` [-] in [0, 1], with shear deformation modulus `k` [m] (Janosi and Hanamoto 1961;
/// Wong 2008 eq. 2.56): `1 - K/(i l) (1 - exp(-i l/K))`, 0 at `i = 0`, rising towards 1.
[[nodiscard]] inline double janosi_hanamoto_factor(double i, double l, double k) {
  const double x = i * l / k;
  if (!(x > 0.0)) return 0.0;
  if (x < 1e-4) return x * (0.5 - x * (1.0 / 6.0 - x / 24.0));  // series, no cancellation
  return 1.0 + std::expm1(-x) / x;
}

/// The Janosi-Hanamoto factor (janosi_hanamoto_factor) and its derivative with respect to the
/// slip `i`: d/di [1 - (1 - exp(-x))/x] with x = i l / k is (l/k) (1 - exp(-x) (1 + x)) / x^2.
/// Returns {factor [-], derivative [-]}; at i <= 0 the derivative is its limit l / (2 k).
[[nodiscard]] inline std::pair<double, double> janosi_hanamoto_factor_and_slope(double i, double l,
                                                                                double k) {
  const double x = i * l / k;
  if (!(x > 0.0)) return {0.0, 0.5 * l / k};
  if (x < 1e-4) {
    // Series, no cancellation: 1/2 - x/3 + x^2/8 for the derivative with respect to x.
    return {x * (0.5 - x * (1.0 / 6.0 - x / 24.0)), (l / k) * (0.5 - x * (1.0 / 3.0 - x / 8.0))};
  }
  const double em1 = std::expm1(-x);  // exp(-x) - 1
  return {1.0 + em1 / x, (l / k) * (-em1 - x * (em1 + 1.0)) / (x * x)};
}

}  // namespace terramech
