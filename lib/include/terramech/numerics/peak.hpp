#pragma once
/// @file peak.hpp
/// The largest value of a function of one variable on an interval: a uniform scan, then
/// Brent's minimisation (Boost.Math) of the negated function around the best scanned point.

#include <boost/math/tools/minima.hpp>

#include <algorithm>
#include <cstdint>

namespace terramech {

/// The point of an interval where a function is largest, and its value there.
struct Peak {
  double x = 0.0;
  double value = 0.0;
};

/// The largest value of `f` on `[lo, hi]` (lo < hi): `f` at `grid + 1` evenly spaced points,
/// then Brent's method on the two grid cells around the best of them, to 30 bits. The ends
/// are among the scanned points, so a function that rises over the whole interval peaks at
/// `hi` exactly. A peak narrower than a grid cell may be missed; the scan is there to find the
/// right cell of a function with one hump (drawbar pull against slip).
template <class F>
[[nodiscard]] Peak find_peak(F&& f, double lo, double hi, int grid = 8) {
  Peak best{lo, f(lo)};
  int best_k = 0;
  const double step = (hi - lo) / grid;
  for (int k = 1; k <= grid; ++k) {
    const double x = k == grid ? hi : lo + step * k;
    const double v = f(x);
    if (v > best.value) {
      best = {x, v};
      best_k = k;
    }
  }
  const double a = lo + step * std::max(0, best_k - 1);
  const double b = best_k + 1 >= grid ? hi : lo + step * (best_k + 1);
  std::uintmax_t iterations = 40;
  const auto [x, neg] =
      boost::math::tools::brent_find_minima([&](double t) { return -f(t); }, a, b, 30, iterations);
  if (-neg > best.value) best = {x, -neg};
  return best;
}

}  // namespace terramech
