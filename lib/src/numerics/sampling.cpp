#include "terramech/numerics/sampling.hpp"

#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

#include "terramech/numerics/random.hpp"

namespace terramech {
namespace {

// A uniform deviate in the open interval (0, 1): the top 53 bits of one output, plus one half,
// times 2^-53.
double open_uniform(std::mt19937_64& engine) {
  return (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53;
}

// A whole number uniform in [0, n), n >= 1: the top 53 bits scaled (the bias, at most
// n / 2^53, is far below anything a sample of a soil shows).
std::size_t below(std::mt19937_64& engine, std::size_t n) {
  const auto k = static_cast<std::size_t>(static_cast<double>(engine() >> 11) * 0x1.0p-53 *
                                          static_cast<double>(n));
  return k < n ? k : n - 1;
}

}  // namespace

const char* sampling_method_name(SamplingMethod method) {
  return method == SamplingMethod::monte_carlo ? "monte-carlo" : "latin-hypercube";
}

std::vector<double> unit_samples(std::size_t samples, std::size_t dimensions, SamplingMethod method,
                                 std::uint64_t seed) {
  std::mt19937_64 engine(TerrainRandom::splitmix64(seed));
  std::vector<double> out(samples * dimensions);
  if (method == SamplingMethod::monte_carlo) {
    for (double& u : out)
      u = open_uniform(engine);
    return out;
  }
  std::vector<std::size_t> strata(samples);
  const double width = 1.0 / static_cast<double>(samples);
  for (std::size_t d = 0; d < dimensions; ++d) {
    std::iota(strata.begin(), strata.end(), std::size_t{0});
    for (std::size_t k = samples; k > 1; --k)
      std::swap(strata[k - 1], strata[below(engine, k)]);
    for (std::size_t k = 0; k < samples; ++k) {
      out[k * dimensions + d] = (static_cast<double>(strata[k]) + open_uniform(engine)) * width;
    }
  }
  return out;
}

double normal_cdf(double x) {
  return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

double normal_quantile(double p) {
  // P. J. Acklam, "An algorithm for computing the inverse normal cumulative distribution
  // function" (2003), coefficients as published.
  constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                          1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                          6.680131188771972e+01, -1.328068155288572e+01};
  constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                          -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                          3.754408661907416e+00};
  constexpr double low = 0.02425;
  double x = 0.0;
  if (p < low || p > 1.0 - low) {
    const double q = std::sqrt(-2.0 * std::log(p < low ? p : 1.0 - p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    if (p > 1.0 - low) x = -x;
  } else {
    const double q = p - 0.5;
    const double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  // One Halley step (Acklam's refinement).
  const double e = normal_cdf(x) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double quantile_type7(const std::vector<double>& sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  const double x = sorted[lo];
  const double y = sorted[lo + 1];
  if (x == y) return x;  // exact when the order statistics agree (also for infinities)
  return x + (h - static_cast<double>(lo)) * (y - x);
}

}  // namespace terramech
