// Soil thrust: Mohr-Coulomb limit, grousers, Janosi-Hanamoto slip factor.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "terramech/models/thrust.hpp"

using terramech::janosi_hanamoto_factor;
using terramech::max_soil_thrust;
using terramech::ShearStrength;

namespace {
const ShearStrength kSand{1040.0, 28.0 * std::numbers::pi / 180.0, 0.01};
}

TEST_CASE("the Mohr-Coulomb limit is A c + W tan phi") {
  CHECK(max_soil_thrust(kSand, 0.5, 1000.0) ==
        Approx(0.5 * 1040 + 1000 * std::tan(kSand.friction_angle)));
  CHECK(max_soil_thrust(ShearStrength{0.0, 0.0, 0.01}, 1.0, 1000.0) == 0.0);
}

TEST_CASE("grousers add to the thrust, and a grouser of zero height changes nothing") {
  const double smooth = max_soil_thrust(kSand, 0.1, 500.0);
  CHECK(max_soil_thrust(kSand, 0.1, 500.0, 0.2, 0.0) == smooth);
  double previous = smooth;
  for (double h = 0.001; h < 0.1; h += 0.001) {
    const double with = max_soil_thrust(kSand, 0.1, 500.0, 0.2, h);
    CHECK(with > previous);
    previous = with;
  }
  // Bekker's factor on the friction term, 1 + 0.64 (h/b) arccot(h/b), tends to 1.64 as h/b
  // grows (arccot x ~ 1/x); with no cohesion the ratio shows it.
  const ShearStrength frictional{0.0, kSand.friction_angle, 0.01};
  CHECK(max_soil_thrust(frictional, 1.0, 1.0, 1.0, 1e6) / max_soil_thrust(frictional, 1.0, 1.0) ==
        Approx(1.64).epsilon(1e-9));
}

TEST_CASE("the Janosi-Hanamoto factor is 0 at zero slip and rises towards 1") {
  CHECK(janosi_hanamoto_factor(0.0, 0.2, 0.01) == 0.0);
  double previous = 0.0;
  for (double i = 0.01; i <= 1.0; i += 0.01) {
    const double f = janosi_hanamoto_factor(i, 0.2, 0.01);
    CHECK(f > previous);
    CHECK(f < 1.0);
    previous = f;
  }
  // 1 - (1 - e^-x)/x with x = i l / K: at x = 1000 the factor is 1 - 1/1000.
  CHECK(janosi_hanamoto_factor(1.0, 10.0, 0.01) == Approx(1.0 - 1e-3).epsilon(1e-15));
  // Small x: the factor is x/2 - x^2/6 + ..., and the series meets the closed form smoothly.
  CHECK(janosi_hanamoto_factor(1e-6, 1.0, 1.0) == Approx(0.5e-6).epsilon(1e-6));
  const double below = janosi_hanamoto_factor(0.99999e-4, 1.0, 1.0);
  const double above = janosi_hanamoto_factor(1.00001e-4, 1.0, 1.0);
  CHECK(above > below);
  CHECK(above - below == Approx(0.5 * 0.00002e-4).epsilon(1e-3));
  // At x = 1: 1 - (1 - 1/e) = 1/e.
  CHECK(janosi_hanamoto_factor(0.5, 0.02, 0.01) == Approx(std::exp(-1.0)).epsilon(1e-15));
}

TEST_CASE("the Janosi-Hanamoto factor's slope is its derivative, across the series switch") {
  using terramech::janosi_hanamoto_factor_and_slope;
  const double l = 0.3;
  const double k = 0.018;  // x = i l / k = 16.7 i
  for (const double i : {1e-7, 5e-6, 5.9e-6, 6.1e-6, 1e-4, 1e-3, 0.01, 0.1, 0.5, 1.0, 3.0}) {
    INFO("slip " << i);
    const auto [factor, slope] = janosi_hanamoto_factor_and_slope(i, l, k);
    CHECK(factor == janosi_hanamoto_factor(i, l, k));
    // Central difference of the factor itself (step small against i, error O(h^2)).
    const double h = 1e-4 * i;
    const double numeric =
        (janosi_hanamoto_factor(i + h, l, k) - janosi_hanamoto_factor(i - h, l, k)) / (2 * h);
    CHECK(slope == Approx(numeric).epsilon(1e-6));
  }
  // The limit at zero slip: l / (2 k).
  CHECK(janosi_hanamoto_factor_and_slope(0.0, l, k).second == Approx(l / (2 * k)));
}
