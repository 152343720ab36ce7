// Uncertainty carried to the report's answer: the sampler, the normal quantile, the sample
// quantiles and the bands of soil_bands (docs/models.md, "Uncertainty").
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fixtures.hpp"
#include "terramech/error.hpp"
#include "terramech/numerics/sampling.hpp"
#include "terramech/performance/verdict.hpp"
#include "terramech/report/uncertainty.hpp"

using namespace terramech;
using Catch::Matchers::Contains;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

PerformanceOptions closed_form() {
  PerformanceOptions o;
  o.model = WheelModel::bekker;
  return o;
}

// The lunar soil with its friction angle uniform on +- `half` [rad].
Soil lunar_phi(double half) {
  Soil s = test_fixtures::lunar_soil();
  s.uncertainty["shear.friction_angle"] = {half, false};
  return s;
}

UncertaintyRequest request(std::size_t n, std::uint64_t seed, unsigned threads = 0) {
  UncertaintyRequest r;
  r.samples = n;
  r.seed = seed;
  r.threads = threads;
  return r;
}

std::vector<const Band*> all_bands(const SoilBands& b) {
  std::vector<const Band*> out{&b.max_slope};
  for (const auto& c : b.cases) {
    for (const Band* x : {&c.drawbar_pull_to_weight, &c.slip, &c.torque, &c.electrical_power,
                          &c.energy_per_metre, &c.mean_torque})
      out.push_back(x);
  }
  return out;
}

void check_identical(const SoilBands& a, const SoilBands& b) {
  const auto x = all_bands(a);
  const auto y = all_bands(b);
  REQUIRE(x.size() == y.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    for (std::size_t q = 0; q < 3; ++q) {
      REQUIRE(x[k]->q[q].has_value() == y[k]->q[q].has_value());
      if (x[k]->q[q]) CHECK(*x[k]->q[q] == *y[k]->q[q]);
    }
  }
  for (std::size_t c = 0; c < a.cases.size(); ++c)
    CHECK(a.cases[c].status_share == b.cases[c].status_share);
}

}  // namespace

TEST_CASE("normal quantile: tabulated values and the inverse of the CDF") {
  // Abramowitz and Stegun (1964), Table 26.5: z for upper tail 0.025 and 0.001.
  CHECK(normal_quantile(0.975) == Approx(1.959963984540054).epsilon(1e-14));
  CHECK(normal_quantile(0.001) == Approx(-3.090232306167814).epsilon(1e-14));
  CHECK(std::abs(normal_quantile(0.5)) < 1e-15);
  CHECK(normal_cdf(1.0) == Approx(0.8413447460685429).epsilon(1e-15));
  for (double p = 1e-10; p < 1.0; p = p < 0.5 ? p * 3.0 : 1.0 - (1.0 - p) / 3.0) {
    INFO(p);
    CHECK(normal_cdf(normal_quantile(p)) == Approx(p).epsilon(1e-12));
    if (p > 1.0 - 1e-9) break;
  }
}

TEST_CASE("quantile type 7 agrees with Hyndman and Fan's definition 7 (R's default)") {
  // R: quantile(1:10, c(0.05, 0.5, 0.95)) gives 1.45, 5.5, 9.55.
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  CHECK(quantile_type7(x, 0.05) == Approx(1.45).epsilon(1e-15));
  CHECK(quantile_type7(x, 0.5) == Approx(5.5).epsilon(1e-15));
  CHECK(quantile_type7(x, 0.95) == Approx(9.55).epsilon(1e-15));
  CHECK(quantile_type7(x, 0.0) == 1.0);
  CHECK(quantile_type7(x, 1.0) == 10.0);
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_FALSE(std::isfinite(quantile_type7({1, 2, inf}, 0.95)));
  CHECK(quantile_type7({1, 2, inf}, 0.25) == 1.5);
}

TEST_CASE("Latin hypercube: one sample per stratum of every coordinate, fixed by the seed") {
  const std::size_t n = 257, d = 3;
  const auto u = unit_samples(n, d, SamplingMethod::latin_hypercube, 42);
  REQUIRE(u.size() == n * d);
  for (std::size_t c = 0; c < d; ++c) {
    std::vector<int> hits(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
      const double x = u[k * d + c];
      REQUIRE(x > 0.0);
      REQUIRE(x < 1.0);
      ++hits[static_cast<std::size_t>(x * n)];
    }
    CHECK(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; }));
  }
  CHECK(u == unit_samples(n, d, SamplingMethod::latin_hypercube, 42));
  CHECK(u != unit_samples(n, d, SamplingMethod::latin_hypercube, 43));
  const auto mc = unit_samples(n, d, SamplingMethod::monte_carlo, 42);
  CHECK(mc == unit_samples(n, d, SamplingMethod::monte_carlo, 42));
  // Monte Carlo: the mean of n uniform deviates is within 4 standard errors of 1/2.
  double mean = 0.0;
  for (const double x : mc)
    mean += x / static_cast<double>(mc.size());
  CHECK(std::abs(mean - 0.5) < 4.0 * std::sqrt(1.0 / 12.0 / static_cast<double>(mc.size())));
}

TEST_CASE("sample_value: the uniform and the truncated normal inverse CDFs") {
  Soil s = test_fixtures::lunar_soil();
  s.uncertainty["shear.friction_angle"] = {5 * kDeg, false};
  s.uncertainty["density"] = {40.0, true};
  s.uncertainty["shear.cohesion"] = {500.0, false};  // wider than the value: cut at 0
  const auto params = sampled_parameters(s);
  REQUIRE(params.size() == 3);
  for (const auto& p : params) {
    if (p.key == "shear.friction_angle") {
      CHECK(sample_value(p, 0.25) == Approx(0.576 - 2.5 * kDeg).epsilon(1e-14));
    } else if (p.key == "density") {
      // Far from the range's ends the truncation is negligible: u = Phi(1) is one sd up.
      CHECK(sample_value(p, normal_cdf(1.0)) == Approx(2472.0 / 1.62 + 40.0).epsilon(1e-12));
      CHECK(sample_value(p, 0.5) == Approx(2472.0 / 1.62).epsilon(1e-14));
    } else {
      CHECK(p.lower == 0.0);
      CHECK(p.upper == 670.0);
      CHECK(sample_value(p, 0.5) == Approx(335.0));
    }
  }
  // A standard deviation near the 50 deg bound is truncated there.
  Soil steep = test_fixtures::lunar_soil();
  steep.shear.friction_angle = 49 * kDeg;
  steep.uncertainty["shear.friction_angle"] = {5 * kDeg, true};
  const auto p = sampled_parameters(steep).front();
  for (double u = 0.001; u < 1.0; u += 0.01) {
    CHECK(sample_value(p, u) <= 50 * kDeg);
    CHECK(sample_value(p, u) >= 0.0);
  }
}

TEST_CASE("uncertainty bands: same seed, same numbers, for 1 and 2 threads") {
  const Vehicle v = test_fixtures::akin_lrv();
  Soil s = lunar_phi(5 * kDeg);
  s.uncertainty["density"] = {40.0, true};
  const std::vector<double> slopes{0.0, 10 * kDeg};
  const auto a = soil_bands(v, s, slopes, closed_form(), request(100, 7, 1), true);
  const auto b = soil_bands(v, s, slopes, closed_form(), request(100, 7, 2), true);
  const auto c = soil_bands(v, s, slopes, closed_form(), request(100, 7, 2), true);
  check_identical(a, b);
  check_identical(b, c);
  const auto other = soil_bands(v, s, slopes, closed_form(), request(100, 8, 2), false);
  CHECK(*other.max_slope.q[0] != *a.max_slope.q[0]);
}

TEST_CASE("uncertainty bands: progress counts every sample once, rising, and ends at the total") {
  const Vehicle v = test_fixtures::akin_lrv();
  Soil s = lunar_phi(5 * kDeg);
  s.uncertainty["density"] = {40.0, true};
  for (const unsigned threads : {1U, 2U}) {
    UncertaintyRequest r = request(101, 7, threads);  // 101: a last block of 5 of the 16
    std::vector<std::size_t> seen;
    r.progress = [&](std::size_t done, std::size_t total) {
      CHECK(total == 101);
      seen.push_back(done);
    };
    const auto with = soil_bands(v, s, {0.0}, closed_form(), r, false);
    REQUIRE(seen.size() == 7);  // ceil(101 / 16) blocks
    CHECK(std::is_sorted(seen.begin(), seen.end()));
    CHECK(seen.front() >= 5);
    CHECK(seen.back() == 101);
    // The display changes nothing of the numbers.
    const auto without = soil_bands(v, s, {0.0}, closed_form(), request(101, 7, threads), false);
    CHECK(*with.max_slope.q[1] == *without.max_slope.q[1]);
  }
}

TEST_CASE("uncertainty bands: ordered P5 <= P50 <= P95") {
  const Vehicle v = test_fixtures::akin_lrv();
  Soil s = lunar_phi(5 * kDeg);
  s.uncertainty["bekker.k_phi"] = {200000.0, true};
  s.uncertainty["shear.shear_deformation_modulus"] = {0.005, false};
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const auto b =
        soil_bands(v, s, {0.0, 8 * kDeg, 16 * kDeg}, closed_form(), request(200, seed), false);
    for (const Band* x : all_bands(b)) {
      if (x->q[0] && x->q[1]) CHECK(*x->q[0] <= *x->q[1]);
      if (x->q[1] && x->q[2]) CHECK(*x->q[1] <= *x->q[2]);
    }
    for (const auto& c : b.cases) {
      double total = 0.0;
      for (const double share : c.status_share)
        total += share;
      CHECK(total == Approx(1.0).epsilon(1e-12));
    }
  }
}

TEST_CASE("uncertainty bands: zero uncertainty collapses every band to the nominal value") {
  const Vehicle v = test_fixtures::akin_lrv();
  Soil s = lunar_phi(0.0);
  s.uncertainty["density"] = {0.0, true};
  const double slope = 5 * kDeg;
  const auto b = soil_bands(v, s, {slope}, closed_form(), request(50, 3), false);
  const SoilModel model = make_soil_model(s, v.gravity);
  const double max_slope = max_climbable_slope(v, model, closed_form()).slope;
  PerformanceOptions o = closed_form();
  o.slope = slope;
  const VehiclePerformance p = evaluate_vehicle(v, model, o);
  REQUIRE(p.operating_point.feasible);
  const CaseBands& c = b.cases.front();
  for (std::size_t q = 0; q < 3; ++q) {
    CHECK(*b.max_slope.q[q] == max_slope);
    CHECK(*c.drawbar_pull_to_weight.q[q] == p.totals.max_drawbar_pull_to_weight);
    CHECK(*c.slip.q[q] == p.operating_point.slip);
    CHECK(*c.torque.q[q] == *p.operating_point.torque_per_driven_wheel);
    CHECK(*c.electrical_power.q[q] == p.operating_point.electrical_power);
    CHECK(*c.energy_per_metre.q[q] == p.operating_point.energy_per_metre);
  }
  CHECK(c.status_share[static_cast<std::size_t>(status(p))] == 1.0);
}

TEST_CASE("uncertainty bands: a wider friction-angle range widens the max-slope band") {
  const Vehicle v = test_fixtures::akin_lrv();
  for (const std::uint64_t seed : {11u, 12u}) {
    double previous_low = 1e9, previous_high = -1e9;
    for (const double half : {1.0, 3.0, 6.0}) {
      const auto b =
          soil_bands(v, lunar_phi(half * kDeg), {0.0}, closed_form(), request(100, seed), false);
      INFO("seed " << seed << ", +- " << half << " deg");
      CHECK(*b.max_slope.q[0] < previous_low);
      CHECK(*b.max_slope.q[2] > previous_high);
      previous_low = *b.max_slope.q[0];
      previous_high = *b.max_slope.q[2];
    }
  }
}

TEST_CASE("uncertainty bands: max slope quantiles are the max slope at the friction angle's") {
  // Max slope rises with the friction angle, so its p-quantile is the max slope of the soil
  // whose friction angle is the p-quantile of the uniform distribution, phi_0 - h + 2 h p.
  // Latin hypercube puts the sample p-quantile of u within 1/N of p: with h = 5 deg and
  // N = 1000, the friction angle within 0.01 deg, and the max slope, which changes by about
  // 1 deg per deg here, within 0.02 deg (plus the root's tolerance).
  const Vehicle v = test_fixtures::akin_lrv();
  const double h = 5 * kDeg;
  const Soil s = lunar_phi(h);
  const auto b = soil_bands(v, s, {0.0}, closed_form(), request(1000, 5), false);
  for (std::size_t q = 0; q < 3; ++q) {
    Soil at = s;
    at.shear.friction_angle = s.shear.friction_angle - h + 2 * h * kBandLevels[q];
    const double expected =
        max_climbable_slope(v, make_soil_model(at, v.gravity), closed_form()).slope;
    INFO("quantile " << kBandLevels[q] << ": " << expected / kDeg << " deg");
    CHECK(std::abs(*b.max_slope.q[q] - expected) < 0.03 * kDeg);
  }
}

TEST_CASE("uncertainty bands: the cannot-climb share follows the verdict at the median slope") {
  // On the slope the nominal (median) friction angle just climbs, every sample with a smaller
  // angle cannot climb and every one with a larger can: half of them, to 1/N.
  const Vehicle v = test_fixtures::akin_lrv();
  const Soil s = lunar_phi(5 * kDeg);
  const double nominal = max_climbable_slope(v, make_soil_model(s, v.gravity), closed_form()).slope;
  const auto b = soil_bands(v, s, {nominal}, closed_form(), request(400, 9), false);
  CHECK(b.cases.front().cannot_climb() == Approx(0.5).margin(0.01));
  // Well below every sample's max slope, none.
  const auto low = soil_bands(v, s, {0.0}, closed_form(), request(400, 9), false);
  CHECK(low.cases.front().cannot_climb() == 0.0);
}

TEST_CASE("uncertainty: a soil without entries and too few samples are errors") {
  const Vehicle v = test_fixtures::akin_lrv();
  CHECK_THROWS_WITH(
      soil_bands(v, test_fixtures::lunar_soil(), {0.0}, closed_form(), request(100, 1), false),
      Contains("no uncertainty entries"));
  CHECK_THROWS_WITH(soil_bands(v, lunar_phi(kDeg), {0.0}, closed_form(), request(1, 1), false),
                    Contains("at least 2"));
}
