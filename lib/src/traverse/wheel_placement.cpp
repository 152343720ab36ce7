#include "terramech/traverse/wheel_placement.hpp"

#include <boost/math/tools/minima.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace terramech {
namespace {

// Bilinear heights between cell centres, with the grid's scales inverted once: the placement
// samples the terrain some 250 times a step.
class Sampler {
 public:
  explicit Sampler(const HeightGrid& dem)
      : dem_(dem),
        g_(dem.geometry),
        inv_x_(1.0 / g_.cell_x),
        inv_y_(1.0 / g_.cell_y),
        x_max_(g_.x_min + g_.width()),
        y_min_(g_.y_min()),
        last_c_(static_cast<double>(g_.columns - 1)),
        last_r_(static_cast<double>(g_.rows - 1)),
        top_c_(std::max(0.0, last_c_ - 1)),
        top_r_(std::max(0.0, last_r_ - 1)) {}

  double operator()(double x, double y, bool& inside) const {
    inside = x >= g_.x_min && x <= x_max_ && y >= y_min_ && y <= g_.y_max;
    const double fc = std::clamp((x - g_.x_min) * inv_x_ - 0.5, 0.0, last_c_);
    const double fr = std::clamp((g_.y_max - y) * inv_y_ - 0.5, 0.0, last_r_);
    const double c0f = std::min(std::floor(fc), top_c_);
    const double r0f = std::min(std::floor(fr), top_r_);
    const auto c0 = static_cast<std::size_t>(c0f);
    const auto r0 = static_cast<std::size_t>(r0f);
    const std::size_t c1 = std::min(c0 + 1, g_.columns - 1);
    const std::size_t r1 = std::min(r0 + 1, g_.rows - 1);
    const double tc = fc - c0f;
    const double tr = fr - r0f;
    const double* row0 = dem_.heights.data() + r0 * g_.columns;
    const double* row1 = dem_.heights.data() + r1 * g_.columns;
    const double top = row0[c0] + (row0[c1] - row0[c0]) * tc;
    const double bottom = row1[c0] + (row1[c1] - row1[c0]) * tc;
    return top + (bottom - top) * tr;
  }

 private:
  const HeightGrid& dem_;
  const GridGeometry& g_;
  double inv_x_, inv_y_, x_max_, y_min_, last_c_, last_r_, top_c_, top_r_;
};

}  // namespace

double terrain_height(const HeightGrid& dem, double x, double y, bool& inside) {
  return Sampler(dem)(x, y, inside);
}

WheelContact place_wheel(const HeightGrid& dem, double x, double y, double heading, double radius,
                         double width, bool dem_has_holes) {
  constexpr int kSamples = 13;
  const Sampler height(dem);
  const double hx = std::cos(heading);
  const double hy = std::sin(heading);
  const double step = 2.0 * radius / (kSamples - 1);
  // The wheel's profile above its lowest point at each sample, the same on every line.
  std::array<double, kSamples> rim{};
  for (int j = 0; j < kSamples; ++j) {
    const double u = -radius + step * j;
    rim[static_cast<std::size_t>(j)] = std::sqrt(std::max(0.0, radius * radius - u * u));
  }
  WheelContact w;
  w.axle_height = -std::numeric_limits<double>::infinity();
  int best_line = 0;
  int best_j = 0;
  std::array<std::array<double, kSamples>, 3> f{};
  for (int line = 0; line < 3; ++line) {
    const double v = 0.5 * width * (line - 1);  // left rim, middle, right rim
    auto& fl = f[static_cast<std::size_t>(line)];
    for (int j = 0; j < kSamples; ++j) {
      const double u = -radius + step * j;
      bool inside = true;
      fl[static_cast<std::size_t>(j)] = height(x + u * hx - v * hy, y + u * hy + v * hx, inside) +
                                        rim[static_cast<std::size_t>(j)];
      w.on_map = w.on_map && inside;
      w.on_data = w.on_data && !std::isnan(fl[static_cast<std::size_t>(j)]);
      if (fl[static_cast<std::size_t>(j)] > w.axle_height) {
        w.axle_height = fl[static_cast<std::size_t>(j)];
        best_line = line;
        best_j = j;
      }
    }
  }
  // Every cell under the wheel (its footprint's circumscribed disc, and a cell more: the
  // bilinear heights reach to the next cell centre) must have a height: on a DEM with holes.
  if (dem_has_holes) {
    for_each_cell_within(
        dem.geometry, x, y,
        std::hypot(radius, 0.5 * width) + std::max(dem.geometry.cell_x, dem.geometry.cell_y),
        [&](std::size_t c, std::size_t r, double, double) {
          if (!dem.has(c, r)) w.on_data = false;
        });
  }
  if (!w.on_data) return w;  // a hole under the wheel: nothing to rest on
  // Refine the contact along the best line by Brent's method between the best sample's
  // neighbours, to about a micrometre (the profile has kinks where the wheel rests on an edge,
  // which a parabola would miss).
  const double v = 0.5 * width * (best_line - 1);
  const auto profile = [&](double u) {
    bool inside = true;
    return -(height(x + u * hx - v * hy, y + u * hy + v * hx, inside) +
             std::sqrt(std::max(0.0, radius * radius - u * u)));
  };
  double u = -radius + step * best_j;
  std::uintmax_t iterations = 30;
  const auto best = boost::math::tools::brent_find_minima(
      profile, std::max(-radius, u - step), std::min(radius, u + step), 17, iterations);
  if (-best.second > w.axle_height) {
    u = best.first;
    w.axle_height = -best.second;
  }
  w.contact_angle = std::asin(std::clamp(u / radius, -1.0, 1.0));
  w.contact_x = x + u * hx - v * hy;
  w.contact_y = y + u * hy + v * hx;
  w.rut_x = x + u * hx;
  w.rut_y = y + u * hy;
  // Across: the terrain's incline between the rims at the contact's offset u.
  const double half = 0.5 * width;
  if (half > 0.0) {
    bool inside = true;
    const double left = height(x + u * hx - half * hy, y + u * hy + half * hx, inside);
    const double right = height(x + u * hx + half * hy, y + u * hy - half * hx, inside);
    w.cross_angle = std::atan((left - right) / width);
  }
  return w;
}

}  // namespace terramech
