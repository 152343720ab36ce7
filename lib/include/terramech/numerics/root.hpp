#pragma once
/// @file root.hpp
/// The one wrapper around root finding: Boost.Math's TOMS 748 on a proven bracket, and its
/// Newton-Raphson where the derivative is at hand. Tolerances and the translation of Boost's
/// errors live here and nowhere else.

#include <boost/math/tools/roots.hpp>
#include <boost/math/tools/toms748_solve.hpp>

#include <cmath>
#include <cstdint>

namespace terramech {

/// A root-finding result; `converged` is false when the bracket did not hold a sign change or
/// the iteration budget ran out, and `message` says which.
struct RootResult {
  double value = 0.0;  ///< the root (midpoint of the final bracket)
  int iterations = 0;  ///< function evaluations used
  bool converged = false;
  const char* message = "";  ///< empty when converged
};

/// Finds a root of `f` in `[lo, hi]` given `f_lo = f(lo)` and `f_hi = f(hi)` of opposite signs
/// (or one of them zero), to `bits` binary digits of relative precision, with at most
/// `max_iterations` evaluations.
template <class F>
[[nodiscard]] RootResult find_root(F&& f, double lo, double hi, double f_lo, double f_hi,
                                   int bits = 48, int max_iterations = 200) {
  RootResult r;
  if (f_lo == 0.0) return {lo, 0, true, ""};
  if (f_hi == 0.0) return {hi, 0, true, ""};
  if (!(std::signbit(f_lo) != std::signbit(f_hi))) {
    r.message = "no sign change over the bracket";
    return r;
  }
  std::uintmax_t iterations = static_cast<std::uintmax_t>(max_iterations);
  try {
    const auto [a, b] = boost::math::tools::toms748_solve(
        f, lo, hi, f_lo, f_hi,
        boost::math::tools::eps_tolerance<double>(static_cast<unsigned>(bits)), iterations);
    r.value = 0.5 * (a + b);
    r.iterations = static_cast<int>(iterations);
    r.converged = iterations < static_cast<std::uintmax_t>(max_iterations);
    if (!r.converged) r.message = "iteration budget exhausted";
  } catch (const boost::math::evaluation_error&) {
    r.message = "root finder failed";
  }
  return r;
}

/// Finds the root of `f` in `[lo, hi]` by Boost.Math's safeguarded Newton-Raphson from `guess`,
/// where `f_and_derivative(x)` returns `std::pair{f(x), f'(x)}`, to `bits` binary digits (the
/// last step smaller than that relative to the root), with at most `max_iterations`
/// evaluations. For a smooth monotone function whose derivative costs little beyond the
/// function, it needs far fewer evaluations than find_root.
template <class F>
[[nodiscard]] RootResult find_root_newton(F&& f_and_derivative, double guess, double lo, double hi,
                                          int bits = 48, int max_iterations = 100) {
  RootResult r;
  std::uintmax_t iterations = static_cast<std::uintmax_t>(max_iterations);
  try {
    r.value = boost::math::tools::newton_raphson_iterate(f_and_derivative, guess, lo, hi, bits,
                                                         iterations);
    r.iterations = static_cast<int>(iterations);
    r.converged = iterations < static_cast<std::uintmax_t>(max_iterations);
    if (!r.converged) r.message = "iteration budget exhausted";
  } catch (const boost::math::evaluation_error&) {
    r.message = "root finder failed";
  }
  return r;
}

}  // namespace terramech
