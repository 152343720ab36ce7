// The fBm base of synthetic terrain (RSVE section 3; Saupe 1988 spectral synthesis;
// models.md section 13): determinism, the RMS height it is asked for, and the variogram of
// the synthesis against its expectation computed here from the spectrum.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "../lib/src/terrain/spectral_field.hpp"
#include "terramech/error.hpp"
#include "terramech/numerics/random.hpp"
#include "terramech/terrain/fbm.hpp"
#include "terramech/terrain/terrain_stats.hpp"

using namespace terramech;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

FbmOptions small(double hurst, std::uint64_t seed) {
  FbmOptions o;
  o.size_x = 32.0;
  o.size_y = 24.0;
  o.resolution = 0.125;
  o.hurst = hurst;
  o.rms = 0.15;
  o.seed = seed;
  return o;
}

// Least-squares slope of ln S against ln L, halved: the Hurst estimate of a variogram.
double hurst_fit(const std::vector<double>& lags, const std::vector<double>& s) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const auto n = static_cast<double>(lags.size());
  for (std::size_t i = 0; i < lags.size(); ++i) {
    const double u = std::log(lags[i]);
    const double v = std::log(s[i]);
    sx += u;
    sy += v;
    sxx += u * u;
    sxy += u * v;
  }
  return 0.5 * (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

TEST_CASE("the terrain random numbers are fixed by the seed and separate by stream") {
  TerrainRandom a(7, TerrainStream::fbm);
  TerrainRandom b(7, TerrainStream::fbm);
  TerrainRandom c(7, TerrainStream::rocks);
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    const double u = a.uniform();
    CHECK(u == b.uniform());
    CHECK(u >= 0.0);
    CHECK(u < 1.0);
    differs = differs || u != c.uniform();
  }
  CHECK(differs);
  // mt19937_64's 10000th output is fixed by the standard (C++ [rand.predef]).
  std::mt19937_64 standard;
  standard.discard(9999);
  CHECK(standard() == 9981545732273789042ULL);
}

TEST_CASE("Poisson and normal deviates have their moments within sampling error") {
  TerrainRandom r(1, TerrainStream::craters);
  constexpr int kDraws = 4000;
  double sum = 0, sum_sq = 0;
  for (int k = 0; k < kDraws; ++k) {
    const auto n = static_cast<double>(r.poisson(40.0));
    sum += n;
    sum_sq += n * n;
  }
  const double mean = sum / kDraws;
  const double var = sum_sq / kDraws - mean * mean;
  CHECK(std::abs(mean - 40.0) < 4.0 * std::sqrt(40.0 / kDraws));
  CHECK(std::abs(var - 40.0) < 4.0 * 40.0 * std::sqrt(2.0 / kDraws));  // var of s^2 ~ 2 s^4/n
  double s1 = 0, s2 = 0;
  for (int k = 0; k < kDraws; ++k) {
    const auto [g1, g2] = r.normal_pair();
    s1 += g1 + g2;
    s2 += g1 * g1 + g2 * g2;
  }
  CHECK(std::abs(s1 / (2 * kDraws)) < 4.0 / std::sqrt(2.0 * kDraws));
  CHECK(std::abs(s2 / (2 * kDraws) - 1.0) < 4.0 * std::sqrt(2.0 / (2 * kDraws)));
}

TEST_CASE("an fBm field has the requested size, RMS height and a level mean plane") {
  const HeightGrid g = generate_fbm(small(0.7, 3));
  CHECK(g.geometry.columns == 256);
  CHECK(g.geometry.rows == 192);
  CHECK_THAT(g.geometry.width(), WithinRel(32.0, 1e-12));
  CHECK_THAT(g.geometry.y_max, WithinRel(24.0, 1e-12));
  CHECK_THAT(rms_about_mean_plane(g), WithinRel(0.15, 1e-12));
  HeightGrid copy = g;
  // Removing the plane again changes nothing: the plane was already level.
  CHECK_THAT(remove_mean_plane(copy), WithinRel(0.15, 1e-12));
  double max_change = 0;
  for (std::size_t i = 0; i < g.heights.size(); ++i)
    max_change = std::max(max_change, std::abs(copy.heights[i] - g.heights[i]));
  CHECK(max_change < 1e-12);
}

TEST_CASE("the same seed gives the same bytes, another seed another field") {
  const HeightGrid a = generate_fbm(small(0.5, 11));
  const HeightGrid b = generate_fbm(small(0.5, 11));
  const HeightGrid c = generate_fbm(small(0.5, 12));
  REQUIRE(a.heights.size() == b.heights.size());
  CHECK(std::memcmp(a.heights.data(), b.heights.data(), a.heights.size() * sizeof(double)) == 0);
  CHECK(a.heights != c.heights);
}

TEST_CASE("bad fBm options are refused") {
  FbmOptions o = small(0.7, 1);
  o.hurst = 0.0;
  CHECK_THROWS_AS(generate_fbm(o), InputError);
  o.hurst = 1.0;
  CHECK_THROWS_AS(generate_fbm(o), InputError);
  o = small(0.7, 1);
  o.size_x = -1.0;
  CHECK_THROWS_AS(generate_fbm(o), InputError);
  o = small(0.7, 1);
  o.resolution = 20.0;  // coarser than half of 32 m
  CHECK_THROWS_AS(generate_fbm(o), InputError);
  o = small(0.7, 1);
  o.resolution = std::nan("");
  CHECK_THROWS_AS(generate_fbm(o), InputError);
  o = small(0.7, 1);
  o.size_x = o.size_y = 10'000.0;
  o.resolution = 0.01;  // 10^12 cells
  CHECK_THROWS_AS(generate_fbm(o), InputError);
}

// E[(z(x+m) - z(x))^2] along x of the periodic synthesis, from its spectrum: every lattice
// coefficient has E|C|^2 = 2 A^2 (A^2 on the self-conjugate points), summed over the full
// lattice with the weight 2 (1 - cos(2 pi kx m / px)).
TEST_CASE("the synthesis has the structure function its spectrum implies") {
  constexpr std::size_t n = 128;
  constexpr double cell = 0.25;
  const std::size_t px = detail::fft_friendly_size((3 * n + 1) / 2);
  for (const double hurst : {0.3, 0.8}) {
    const double power = -0.5 * (hurst + 1.0);
    const auto amplitude = [power](double f2) { return std::pow(f2, power); };
    const std::vector<std::size_t> lags{1, 2, 4, 8, 16};
    std::vector<double> expected(lags.size(), 0.0);
    for (std::size_t j = 0; j < px; ++j) {
      const double ky = j <= px / 2 ? double(j) : double(j) - double(px);
      for (std::size_t i = 0; i < px; ++i) {
        const double kx = i <= px / 2 ? double(i) : double(i) - double(px);
        const double f2 = (kx * kx + ky * ky) / (double(px) * cell * double(px) * cell);
        if (f2 == 0.0) continue;
        const bool self = (i == 0 || i == px / 2) && (j == 0 || j == px / 2);
        const double a2 = amplitude(f2) * amplitude(f2) * (self ? 1.0 : 2.0);
        for (std::size_t k = 0; k < lags.size(); ++k) {
          expected[k] +=
              a2 * 2.0 * (1.0 - std::cos(2.0 * M_PI * kx * double(lags[k]) / double(px)));
        }
      }
    }
    constexpr int kSeeds = 24;
    std::vector<double> mean(lags.size(), 0.0);
    for (int seed = 1; seed <= kSeeds; ++seed) {
      TerrainRandom random(static_cast<std::uint64_t>(seed), TerrainStream::fbm);
      const std::vector<double> z = detail::spectral_field(n, n, cell, cell, amplitude, random);
      for (std::size_t k = 0; k < lags.size(); ++k) {
        double s = 0;
        for (std::size_t r = 0; r < n; ++r)
          for (std::size_t c = 0; c + lags[k] < n; ++c) {
            const double d = z[r * n + c + lags[k]] - z[r * n + c];
            s += d * d;
          }
        mean[k] += s / double(n * (n - lags[k])) / kSeeds;
      }
    }
    for (std::size_t k = 0; k < lags.size(); ++k) {
      // 24 fields of 128 rows: the relative sampling error of the mean is a few per cent at
      // short lags, more at long ones (few independent increments).
      const double tolerance = 0.06 + 0.02 * double(k);
      CHECK_THAT(mean[k], WithinRel(expected[k], tolerance));
    }
    // The Hurst exponent the expected variogram implies over the estimator's lags is close to
    // the spectral H: the method's bias (docs/terrain.md).
    CHECK(std::abs(hurst_fit({2 * cell, 4 * cell, 8 * cell, 16 * cell},
                             {expected[1], expected[2], expected[3], expected[4]}) -
                   hurst) < 0.1);
  }
}

TEST_CASE("the variogram estimate of H rises with H and is near it for mid-range H") {
  double previous = 0.0;
  for (const double hurst : {0.3, 0.5, 0.7, 0.9}) {
    double mean = 0.0;
    constexpr int kSeeds = 6;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      FbmOptions o = small(hurst, static_cast<std::uint64_t>(seed));
      o.size_x = o.size_y = 64.0;
      mean += terrain_statistics(generate_fbm(o)).hurst.value() / kSeeds;
    }
    CHECK(mean > previous + 0.1);
    previous = mean;
    // docs/terrain.md tabulates this bias: +0.04 at H = 0.3 down to -0.1 at H = 0.9.
    CHECK(std::abs(mean - hurst) < 0.12);
    if (hurst == 0.5) CHECK(std::abs(mean - hurst) < 0.03);
  }
}
