#pragma once
// Number formatting and tick steps shared by the SVG plots. Internal to the library.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace terramech::io::detail {

inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

inline std::string tick_label(double v, double step) {
  char buf[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, decimals),
                std::abs(v) < 1e-12 * step ? 0.0 : v);
  return buf;
}

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `target` intervals.
inline double nice_step(double span, int target) {
  const double raw = span / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / power;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * power;
}

// The multiples of `step` in [lo, hi] (with a relative slack of 1e-9 at the top), counted by
// an integer so that no rounding accumulates.
inline std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> out;
  const auto first = static_cast<long>(std::ceil(lo / step - 1e-9));
  const auto last = static_cast<long>(std::floor(hi / step + 1e-9));
  for (long k = first; k <= last; ++k)
    out.push_back(static_cast<double>(k) * step);
  return out;
}

}  // namespace terramech::io::detail
