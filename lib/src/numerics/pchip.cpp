#include "terramech/numerics/pchip.hpp"

#include <algorithm>
#include <iterator>

namespace terramech {

std::vector<double> pchip_slopes(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = x.size();
  std::vector<double> m(n, 0.0);
  if (n < 2) return m;
  const auto secant = [&](std::size_t k) { return (y[k + 1] - y[k]) / (x[k + 1] - x[k]); };
  m[0] = secant(0);
  m[n - 1] = secant(n - 2);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
    const double d0 = secant(k - 1), d1 = secant(k);
    if (d0 == 0.0 || d1 == 0.0 || (d0 > 0.0) != (d1 > 0.0)) {
      m[k] = 0.0;
    } else {
      const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
      m[k] = (w1 + w2) / (w1 / d0 + w2 / d1);
    }
  }
  return m;
}

PchipCurve::PchipCurve(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)), m_(pchip_slopes(x_, y_)) {}

double PchipCurve::operator()(double t) const {
  // The interval [x_k, x_{k+1}] holding t; a node returns its value exactly.
  const auto it = std::upper_bound(x_.begin(), x_.end(), t);
  if (it == x_.begin()) return y_.front();
  if (it == x_.end()) return y_.back();
  const auto k = static_cast<std::size_t>(std::distance(x_.begin(), it)) - 1;
  if (t == x_[k]) return y_[k];
  return hermite(t, x_[k], x_[k + 1], y_[k], y_[k + 1], m_[k], m_[k + 1]);
}

}  // namespace terramech
