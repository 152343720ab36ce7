#pragma once
/// @file pchip.hpp
/// Piecewise cubic Hermite interpolation that preserves the shape of the data (PCHIP):
/// monotone data give a monotone interpolant and no overshoot at a peak. The node derivatives
/// are those of Fritsch and Butland (1984) as Boost.Math's `pchip` computes them: zero where
/// the neighbouring secants differ in sign (or one vanishes), else the weighted harmonic mean
/// `(w1 + w2) / (w1 / d_{k-1} + w2 / d_k)` with `w1 = 2 h_k + h_{k-1}`, `w2 = h_k + 2 h_{k-1}`;
/// at the two ends the secant of the end interval. Two nodes give the straight line. Boost's
/// `pchip` needs four nodes; wheel tests often have three, hence this small version
/// (docs/models.md, "Test data as a wheel model").

#include <cstddef>
#include <span>
#include <vector>

namespace terramech {

/// The node derivatives of the PCHIP through (x[k], y[k]); `x` strictly increasing, at least
/// two nodes. Units: y per x.
[[nodiscard]] std::vector<double> pchip_slopes(std::span<const double> x,
                                               std::span<const double> y);

/// The cubic Hermite interpolant at `t` in [x0, x1] with values y0, y1 and derivatives m0, m1
/// at the ends.
[[nodiscard]] inline double hermite(double t, double x0, double x1, double y0, double y1, double m0,
                                    double m1) {
  const double h = x1 - x0;
  const double s = (t - x0) / h;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * y1 +
         (s3 - s2) * h * m1;
}

/// The weights of hermite() at `t` in [x0, x1], the interval's width folded into the slopes'
/// weights: for curves sharing the interval (a table's curves over one slip grid) the weights
/// are computed once and each value is four products and three sums, the same operations in
/// the same order as hermite()'s, so the same double.
struct HermiteWeights {
  double y0 = 0.0, m0 = 0.0, y1 = 0.0, m1 = 0.0;
  bool at_left = false;  ///< t == x0: the value is y0 itself (as on_interval gives it)
};

[[nodiscard]] inline HermiteWeights hermite_weights(double t, double x0, double x1) {
  const double h = x1 - x0;
  const double s = (t - x0) / h;
  const double s2 = s * s, s3 = s2 * s;
  return {2 * s3 - 3 * s2 + 1, (s3 - 2 * s2 + s) * h, -2 * s3 + 3 * s2, (s3 - s2) * h, t == x0};
}

/// A PCHIP curve through fixed nodes.
class PchipCurve {
 public:
  PchipCurve() = default;
  /// @param x strictly increasing nodes, at least two
  /// @param y values at the nodes
  PchipCurve(std::vector<double> x, std::vector<double> y);

  /// The interpolant at `t`, which must lie in [front(), back()]; the node value exactly at a
  /// node.
  [[nodiscard]] double operator()(double t) const;

  /// The interpolant at `t` on the interval [x_k, x_{k+1}] the caller found (for curves that
  /// share their nodes); `k` < nodes - 1.
  [[nodiscard]] double on_interval(std::size_t k, double t) const {
    if (t == x_[k]) return y_[k];
    return hermite(t, x_[k], x_[k + 1], y_[k], y_[k + 1], m_[k], m_[k + 1]);
  }
  /// on_interval(k, t) from hermite_weights(t, x[k], x[k + 1]), to the bit.
  [[nodiscard]] double on_interval(std::size_t k, const HermiteWeights& w) const {
    if (w.at_left) return y_[k];
    return w.y0 * y_[k] + w.m0 * m_[k] + w.y1 * y_[k + 1] + w.m1 * m_[k + 1];
  }

  [[nodiscard]] double front() const { return x_.front(); }
  [[nodiscard]] double back() const { return x_.back(); }
  [[nodiscard]] bool covers(double t) const { return t >= x_.front() && t <= x_.back(); }
  [[nodiscard]] const std::vector<double>& nodes() const { return x_; }
  [[nodiscard]] const std::vector<double>& values() const { return y_; }

 private:
  std::vector<double> x_, y_, m_;
};

}  // namespace terramech
