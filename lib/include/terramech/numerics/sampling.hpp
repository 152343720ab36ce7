#pragma once
/// @file sampling.hpp
/// Deterministic sampling of a unit hypercube (Latin hypercube or plain Monte Carlo), the
/// standard normal distribution's CDF and quantile, and sample quantiles. Defined here to the
/// bit so that a seed gives the same samples with every standard library (docs/models.md,
/// "Uncertainty"): the engine is std::mt19937_64 (its sequence is fixed by the C++ standard),
/// seeded with SplitMix64(seed); std:: distributions are not used.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace terramech {

/// How the unit hypercube is sampled.
enum class SamplingMethod {
  /// McKay, Beckman and Conover (1979): each coordinate's N strata of width 1/N hold one
  /// sample each, in an independent random order per coordinate, at a uniform point within.
  latin_hypercube,
  monte_carlo,  ///< independent uniform coordinates
};

/// "latin-hypercube" or "monte-carlo", the word of the CLI and the JSON.
[[nodiscard]] const char* sampling_method_name(SamplingMethod method);

/// `samples` points of the unit hypercube of dimension `dimensions`, row-major (point k's
/// coordinate d at k * dimensions + d), every coordinate in the open interval (0, 1).
/// Drawn in this order from one engine: Monte Carlo, the coordinates point by point; Latin
/// hypercube, per coordinate a Fisher-Yates shuffle of the strata then one offset per point.
[[nodiscard]] std::vector<double> unit_samples(std::size_t samples, std::size_t dimensions,
                                               SamplingMethod method, std::uint64_t seed);

/// The standard normal CDF Phi(x) = erfc(-x / sqrt 2) / 2 [-].
[[nodiscard]] double normal_cdf(double x);

/// The standard normal quantile Phi^-1(p) for p in (0, 1): Acklam's rational approximation
/// (relative error 1.15e-9) refined by one Halley step on normal_cdf, to about 1e-15.
[[nodiscard]] double normal_quantile(double p);

/// The quantile `p` in [0, 1] of `sorted` (ascending, not empty) by Hyndman and Fan's (1996)
/// definition 7, linear interpolation between order statistics: h = (N - 1) p,
/// Q = x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]). Infinite order statistics
/// give an infinite (or NaN) result, which the caller reads as "not reached".
[[nodiscard]] double quantile_type7(const std::vector<double>& sorted, double p);

}  // namespace terramech
