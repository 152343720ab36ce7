// Bekker and Reece pressure-sinkage.
#include <catch2/catch.hpp>

#include <cmath>

#include "terramech/models/pressure_sinkage.hpp"

using namespace terramech;

TEST_CASE("Bekker plate sinkage inverts the pressure-sinkage relation") {
  const BekkerModuli sand{1.1, 990.0, 1528430.0, {}};
  for (double b = 0.05; b < 1.0; b *= 1.5) {
    for (double z = 0.001; z < 0.3; z *= 2) {
      CHECK(bekker_plate_sinkage(sand, b, bekker_pressure(sand, b, z)) == Approx(z).epsilon(1e-13));
    }
  }
  // With k_c > 0 a wider plate sinks more under the same pressure (k_c/b falls); with k_c = 0
  // the width does not matter.
  CHECK(bekker_plate_sinkage(sand, 0.2, 5e4) > bekker_plate_sinkage(sand, 0.1, 5e4));
  const BekkerModuli frictional{1.1, 0.0, 1528430.0, {}};
  CHECK(bekker_plate_sinkage(frictional, 0.2, 5e4) == bekker_plate_sinkage(frictional, 0.1, 5e4));
}

TEST_CASE("Reece's form equals Bekker's with equivalent moduli at one width, and inverts") {
  // p = (A + B b)(z/b)^n = (A b^(-n) + B b^(1-n)) z^n, which is Bekker's (k_c/b + k_phi) z^n
  // with k_c = A b^(1-n) and k_phi = B b^(1-n) at that width b (Reece 1965's definitions).
  ReeceModuli r;
  r.n = 0.8;
  r.k_c_prime = 20.0;
  r.k_phi_prime = 300.0;
  const double c = 1000.0;
  const double gamma = 15000.0;
  const auto k = reece_coefficients(r, c, gamma);
  CHECK(k.a == 20000.0);
  CHECK(k.b == 4.5e6);
  const double b = 0.25;
  const BekkerModuli equivalent{0.8, k.a * std::pow(b, 1 - 0.8), k.b * std::pow(b, 1 - 0.8), {}};
  for (double z = 0.001; z < 0.2; z *= 2) {
    CHECK(reece_pressure(r, k, b, z) == Approx(bekker_pressure(equivalent, b, z)).epsilon(1e-13));
    CHECK(reece_plate_sinkage(r, k, b, reece_pressure(r, k, b, z)) == Approx(z).epsilon(1e-13));
  }
  // Given as the combined moduli k_1, k_2 of Wong and Reece (1967), they are used as they are.
  ReeceModuli combined;
  combined.n = 0.47;
  combined.k_1 = 137895.0;
  combined.k_2 = 678600.0;
  const auto kc = reece_coefficients(combined, c, gamma);
  CHECK(kc.a == 137895.0);
  CHECK(kc.b == 678600.0);
}
