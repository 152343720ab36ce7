// Rock distributions and the mean free path (RMPET section 3.2).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "quadrature.hpp"
#include "terramech/error.hpp"
#include "terramech/performance/terrainability.hpp"
#include "terramech/rocks/mean_free_path.hpp"

using namespace terramech;

namespace {

// RMPET Fig. 5 (the seed, section 3.2): limiting rock diameter [m], number of rocks (per
// 25 m^2, VL2 number law), rock height [m] (VL2 relation), MFP [m].
struct Fig5Row {
  double d0;
  int rocks;
  double height;
  double mfp;
};
const Fig5Row kFig5[] = {{1, 0, 0.514, 97.63947},         {0.8, 0, 0.4128, 56.414367},
                         {0.6, 1, 0.3116, 32.551680},     {0.55, 1, 0.2863, 28.368099},
                         {0.5, 2, 0.261, 24.721636},      {0.4, 6, 0.2104, 18.774170},
                         {0.325, 11, 0.17245, 15.273541}, {0.3, 14, 0.1598, 14.258529},
                         {0.25, 21, 0.1345, 12.426980},   {0.22, 27, 0.11932, 11.443466},
                         {0.2, 32, 0.1092, 10.831652},    {0.13, 58, 0.07378, 8.9381538},
                         {0.1, 74, 0.0586, 8.2324342},    {0.075, 91, 0.04595, 7.6875223},
                         {0.05, 112, 0.0333, 7.179094},   {0.03, 133, 0.02318, 6.7969654},
                         {0.015, 150, 0.01558, 6.5240027}};

// Integral of f over [a, inf) by Simpson's rule on a truncated, substituted interval.
template <class F>
double tail_integral(F f, double a, double q) {
  // Beyond a + 40/q the exponential factor is below e^-40.
  return test_support::simpson(f, a, a + 40.0 / q, 200000);
}

}  // namespace

TEST_CASE("the Fig. 5 rock counts and heights are the VL2 laws") {
  const auto vl2 = viking_number_law(2);
  const auto h = viking_height_law(2);
  for (const auto& row : kFig5) {
    INFO("D0 = " << row.d0);
    CHECK(static_cast<int>(std::floor(25.0 * cumulative_number(vl2, row.d0))) == row.rocks);
    // The seed prints five decimals; its last row (0.01558 for 0.01559) is one unit low.
    CHECK(h.slope * row.d0 + h.offset == Approx(row.height).margin(1.01e-5));
    CHECK(limiting_diameter(h, h.slope * row.d0 + h.offset) == Approx(row.d0).margin(1e-12));
  }
}

TEST_CASE("the seed's MFP column is eq. 17 without the M1 term of its denominator") {
  // Reading of RMPET Fig. 5: with rho = K exp(-q D) (VL2 area law, K = 0.176, q = 2.73) its MFP
  // column is (1 - (r/2) M1 - M2/2) / (r M0) for a diagonal r = 2.397 m, to 0.5 % on every row;
  // the printed eq. 17 has r M0 + M1 below. This checks the moments against the seed's numbers.
  const auto vl2 = viking_area_law(2);
  const double r = 2.397;
  for (const auto& row : kFig5) {
    INFO("D0 = " << row.d0);
    const auto m = rock_moments(vl2, MfpMode::seed, row.d0);
    const double seed_form = (1.0 - 0.5 * r * m.m1 - 0.5 * m.m2) / (r * m.m0);
    CHECK(seed_form == Approx(row.mfp).epsilon(0.005));
    // Eq. 17 as printed gives a shorter path, by the factor r M0 / (r M0 + M1).
    const auto eq17 = mean_free_path(vl2, MfpMode::seed, r, row.d0);
    CHECK(eq17.mean_free_path == Approx(seed_form * r * m.m0 / (r * m.m0 + m.m1)).epsilon(1e-12));
  }
}

TEST_CASE("the closed-form moments match direct numerical integration of eq. 16") {
  for (const auto& rocks : {viking_number_law(1), viking_number_law(2), viking_area_law(1),
                            viking_area_law(2), golombek_law(0.07), golombek_law(0.19)}) {
    for (const auto mode : {MfpMode::physical, MfpMode::seed}) {
      for (const double d0 : {0.05, 0.2, 0.6}) {
        INFO(rocks.name << " mode " << static_cast<int>(mode) << " D0 " << d0);
        const auto rho = [&](double d) { return mfp_density(rocks, mode, d); };
        const double q = rocks.exponent;
        const auto m = rock_moments(rocks, mode, d0);
        CHECK(m.m0 == Approx(tail_integral(rho, d0, q)).epsilon(1e-8));
        CHECK(m.m1 ==
              Approx(tail_integral([&](double d) { return d * rho(d); }, d0, q)).epsilon(1e-8));
        CHECK(m.m2 ==
              Approx(tail_integral([&](double d) { return d * d * rho(d); }, d0, q)).epsilon(1e-8));
        // x solves eq. 16: Int (x + D/2)(r + D) rho dD = 1.
        const double r = 2.0;
        const double x = mean_free_path(rocks, mode, r, d0).mean_free_path;
        if (x > 0.0) {
          const double lhs =
              tail_integral([&](double d) { return (x + 0.5 * d) * (r + d) * rho(d); }, d0, q);
          CHECK(lhs == Approx(1.0).epsilon(1e-7));
        }
      }
    }
  }
}

TEST_CASE("each law's cumulative number, area and density are consistent") {
  for (const auto& rocks : {viking_number_law(2), viking_area_law(2), golombek_law(0.1)}) {
    INFO(rocks.name);
    const double d = 0.3;
    const double q = rocks.exponent;
    // N(D) = Int_D^inf n, F(D) = Int_D^inf (pi x^2/4) n.
    CHECK(cumulative_number(rocks, d) ==
          Approx(tail_integral([&](double x) { return number_density(rocks, x); }, d, q))
              .epsilon(1e-8));
    CHECK(cumulative_area(rocks, d) == Approx(tail_integral(
                                                  [&](double x) {
                                                    return 0.25 * std::numbers::pi * x * x *
                                                           number_density(rocks, x);
                                                  },
                                                  d, q))
                                           .epsilon(1e-8));
  }
  // Golombek et al. 2003: q(k) = 1.79 + 0.152/k; at k = 0.07 (about VL1) q = 3.96.
  CHECK(golombek_law(0.07).exponent == Approx(1.79 + 0.152 / 0.07));
  CHECK_THROWS_WITH(golombek_law(1.2), Catch::Matchers::Contains("must be in (0, 1)"));
}

TEST_CASE("the mean free path grows with the limiting diameter and shrinks with the vehicle") {
  const auto vl2 = viking_number_law(2);
  double previous = 0.0;
  for (double d0 = 0.05; d0 < 1.0; d0 += 0.05) {
    const double x = mean_free_path(vl2, MfpMode::physical, 2.0, d0).mean_free_path;
    CHECK(x > previous);
    CHECK(mean_free_path(vl2, MfpMode::physical, 3.0, d0).mean_free_path < x);
    previous = x;
  }
  // An area law diverges at D0 = 0: a clear error, not a number.
  CHECK_THROWS_WITH(mean_free_path(viking_area_law(2), MfpMode::physical, 2.0, 0.0),
                    Catch::Matchers::Contains("diverges"));
  CHECK_THROWS_AS(mean_free_path(vl2, MfpMode::physical, -1.0, 0.2), InputError);
}

TEST_CASE("Monte Carlo traverses agree with the Poisson mean distance within their error") {
  // A fixed seed; the tolerance is four standard errors of the sample mean.
  for (const auto& rocks : {viking_number_law(2), golombek_law(0.16)}) {
    const double r = 2.0;
    const double d0 = 0.3;
    const auto analytic = mean_free_path(rocks, MfpMode::physical, r, d0);
    const auto mc = monte_carlo_mean_free_path(rocks, r, d0, 1'000'000, 42);
    INFO(rocks.name << ": MC " << mc.mean << " +- " << mc.stderr_ << ", exact "
                    << analytic.poisson_mean_distance << ", eq. 17 " << analytic.mean_free_path);
    CHECK(mc.samples > 1000);
    CHECK(std::abs(mc.mean - analytic.poisson_mean_distance) < 4.0 * mc.stderr_);
    // Eq. 17 is the first-order form of the same mean: (1 - a)/b against exp(-a)/b.
    const double a = analytic.hazards_at_start;
    CHECK(std::abs(analytic.mean_free_path - analytic.poisson_mean_distance) <=
          0.5 * a * a / analytic.hazards_per_metre + 1e-12);
  }
}

TEST_CASE("step climbing follows the quasi-static formulas") {
  // docs/models.md section 11: no push, r (1 - 1/sqrt(1 + mu^2)); pushed by an equal axle at
  // full traction, 2 mu^2 r / (1 + mu^2).
  const double r = 0.25;
  const double mu = 0.7;
  CHECK(step_climbing_height(r, mu, 0.0) == Approx(r * (1 - 1 / std::sqrt(1 + mu * mu))));
  CHECK(step_climbing_height(r, mu, mu) == Approx(2 * mu * mu * r / (1 + mu * mu)));
  CHECK(step_climbing_height(r, 5.0, 5.0) == Approx(r));  // capped at the axle height
  Vehicle v;
  v.wheels = WheelSet{6, 0.5, 0.4, 6, {}, 3, {}};
  v.geometry.ground_clearance = 0.1;
  CHECK(*max_negotiable_rock_height(v) == 0.1);
  v.geometry.ground_clearance = 0.6;
  CHECK(*max_negotiable_rock_height(v) == Approx(step_climbing_height(0.25, 0.7, 1.4)));
  // Static stability (docs/models.md section 11): lateral atan((B/2)/h), longitudinal
  // atan((L/2)/h) with the CG midway; B = 2 h gives 45 deg.
  CHECK_FALSE(lateral_tip_over_angle(v).has_value());
  v.geometry.track_width = 2.0;
  v.geometry.cg_height = 1.0;
  v.geometry.wheelbase = 2.0 * std::sqrt(3.0);
  CHECK(*lateral_tip_over_angle(v) == Approx(std::numbers::pi / 4));
  CHECK(*longitudinal_tip_over_angle(v) == Approx(std::numbers::pi / 3));
}
