#include "terramech/io/svg_region.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/svg_axes.hpp"
#include "terramech/io/svg_plot.hpp"  // escape_html

namespace terramech::io {
namespace {

using detail::nice_step;
using detail::num;
using detail::tick_label;

const char* const kBoundaryColours[] = {"#d62728", "#1f77b4", "#9467bd", "#ff7f0e",
                                        "#8c564b", "#e377c2", "#17becf", "#2ca02c"};
constexpr const char* kFeasibleFill = "#c7e9c0";
constexpr const char* kOptimumColour = "#000000";

// The zero contour of `f` on the grid as an SVG path, by marching squares with linear
// interpolation along the cell edges (the saddle cases are split by the cell's mean).
template <class ToX, class ToY>
std::string zero_contour(const std::vector<double>& xs, const std::vector<double>& ys,
                         const std::vector<double>& f, double level, ToX sx, ToY sy) {
  const std::size_t nx = xs.size();
  std::string d;
  auto at = [&](std::size_t ix, std::size_t iy) { return f[iy * nx + ix] - level; };
  auto cross = [](double a, double b) { return a / (a - b); };
  for (std::size_t iy = 0; iy + 1 < ys.size(); ++iy) {
    for (std::size_t ix = 0; ix + 1 < nx; ++ix) {
      const double v[4] = {at(ix, iy), at(ix + 1, iy), at(ix + 1, iy + 1), at(ix, iy + 1)};
      if (!std::all_of(std::begin(v), std::end(v), [](double x) { return std::isfinite(x); })) {
        continue;
      }
      const double x0 = xs[ix], x1 = xs[ix + 1], y0 = ys[iy], y1 = ys[iy + 1];
      // Crossing points on the four edges: bottom, right, top, left.
      std::pair<double, double> p[4];
      bool has[4];
      has[0] = (v[0] > 0) != (v[1] > 0);
      if (has[0]) p[0] = {x0 + (x1 - x0) * cross(v[0], v[1]), y0};
      has[1] = (v[1] > 0) != (v[2] > 0);
      if (has[1]) p[1] = {x1, y0 + (y1 - y0) * cross(v[1], v[2])};
      has[2] = (v[3] > 0) != (v[2] > 0);
      if (has[2]) p[2] = {x0 + (x1 - x0) * cross(v[3], v[2]), y1};
      has[3] = (v[0] > 0) != (v[3] > 0);
      if (has[3]) p[3] = {x0, y0 + (y1 - y0) * cross(v[0], v[3])};
      const int n = has[0] + has[1] + has[2] + has[3];
      auto segment = [&](int a, int b) {
        // Appended piece by piece (GCC 12 warns falsely on a chain of string operator+).
        d += 'M';
        d += num(sx(p[a].first));
        d += ',';
        d += num(sy(p[a].second));
        d += 'L';
        d += num(sx(p[b].first));
        d += ',';
        d += num(sy(p[b].second));
      };
      if (n == 2) {
        int e[2] = {0, 0};
        int k = 0;
        for (int i = 0; i < 4; ++i) {
          if (has[i]) e[k++] = i;
        }
        segment(e[0], e[1]);
      } else if (n == 4) {
        const bool centre = (v[0] + v[1] + v[2] + v[3]) > 0;
        if (centre == (v[0] > 0)) {
          segment(0, 1);
          segment(2, 3);
        } else {
          segment(0, 3);
          segment(1, 2);
        }
      }
    }
  }
  return d;
}

}  // namespace

std::string svg_region(const RegionSpec& spec) {
  constexpr double kWidth = 780, kHeight = 480;
  constexpr double kLeft = 80, kRight = 330, kTop = 40, kBottom = 60;
  const std::size_t nx = spec.xs.size();
  const std::size_t ny = spec.ys.size();
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"region\" width=\"" << kWidth
    << "\" height=\"" << kHeight << "\" viewBox=\"0 0 " << kWidth << " " << kHeight
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << kWidth << "\" height=\"" << kHeight
    << "\" fill=\"white\"/>\n"
    << "<text x=\"" << (kLeft + (kWidth - kLeft - kRight) / 2)
    << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << escape_html(spec.title)
    << "</text>\n";
  if (nx < 2 || ny < 2) {
    o << "</svg>\n";
    return o.str();
  }
  const double x_min = spec.xs.front(), x_max = spec.xs.back();
  const double y_min = spec.ys.front(), y_max = spec.ys.back();
  const double pw = kWidth - kLeft - kRight;
  const double ph = kHeight - kTop - kBottom;
  auto sx = [&](double x) { return kLeft + (x - x_min) / (x_max - x_min) * pw; };
  auto sy = [&](double y) { return kTop + (y_max - y) / (y_max - y_min) * ph; };

  // Feasible cells: each grid point owns the cell around it; runs along a row are merged.
  const double hx = pw / static_cast<double>(nx - 1);
  const double hy = ph / static_cast<double>(ny - 1);
  for (std::size_t iy = 0; iy < ny; ++iy) {
    std::size_t ix = 0;
    while (ix < nx) {
      if (!spec.feasible[iy * nx + ix]) {
        ++ix;
        continue;
      }
      const std::size_t start = ix;
      while (ix < nx && spec.feasible[iy * nx + ix])
        ++ix;
      const double left = std::max(kLeft, sx(spec.xs[start]) - hx / 2);
      const double right = std::min(kLeft + pw, sx(spec.xs[ix - 1]) + hx / 2);
      const double top = std::max(kTop, sy(spec.ys[iy]) - hy / 2);
      const double bottom = std::min(kTop + ph, sy(spec.ys[iy]) + hy / 2);
      o << "<rect class=\"feasible\" x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\""
        << num(right - left) << "\" height=\"" << num(bottom - top) << "\" fill=\"" << kFeasibleFill
        << "\"/>\n";
    }
  }
  // Grid and ticks.
  const double x_step = nice_step(x_max - x_min, 8);
  const double y_step = nice_step(y_max - y_min, 6);
  for (const double y : detail::ticks(y_min, y_max, y_step)) {
    o << "<line x1=\"" << num(kLeft) << "\" x2=\"" << num(kLeft + pw) << "\" y1=\"" << num(sy(y))
      << "\" y2=\"" << num(sy(y)) << "\" stroke=\"#ddd\" stroke-opacity=\"0.6\"/>\n"
      << "<text x=\"" << num(kLeft - 6) << "\" y=\"" << num(sy(y) + 4) << "\" text-anchor=\"end\">"
      << tick_label(y, y_step) << "</text>\n";
  }
  for (const double x : detail::ticks(x_min, x_max, x_step)) {
    o << "<line x1=\"" << num(sx(x)) << "\" x2=\"" << num(sx(x)) << "\" y1=\"" << num(kTop)
      << "\" y2=\"" << num(kTop + ph) << "\" stroke=\"#ddd\" stroke-opacity=\"0.6\"/>\n"
      << "<text x=\"" << num(sx(x)) << "\" y=\"" << num(kTop + ph + 18)
      << "\" text-anchor=\"middle\">" << tick_label(x, x_step) << "</text>\n";
  }
  // Objective contours at five levels between its extremes over the points where it is finite.
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 0; k < spec.objective.values.size(); ++k) {
    const double v = spec.objective.values[k];
    if (!std::isfinite(v) || std::abs(v) >= 1e8) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (hi > lo) {
    for (int k = 1; k <= 5; ++k) {
      const double level = lo + (hi - lo) * k / 6.0;
      const std::string d = zero_contour(spec.xs, spec.ys, spec.objective.values, level, sx, sy);
      if (d.empty()) continue;
      o << "<path class=\"objective\" d=\"" << d
        << "\" fill=\"none\" stroke=\"#777\" stroke-width=\"1\" stroke-dasharray=\"4 3\"/>\n";
    }
  }
  // Requirement boundaries and the legend.
  double ly = kTop + 8;
  o << "<rect x=\"" << num(kLeft + pw + 12) << "\" y=\"" << num(ly)
    << "\" width=\"14\" height=\"10\" fill=\"" << kFeasibleFill << "\"/>\n<text x=\""
    << num(kLeft + pw + 32) << "\" y=\"" << num(ly + 9) << "\">feasible</text>\n";
  for (std::size_t j = 0; j < spec.slacks.size(); ++j) {
    const char* colour = kBoundaryColours[j % std::size(kBoundaryColours)];
    const std::string d = zero_contour(spec.xs, spec.ys, spec.slacks[j].values, 0.0, sx, sy);
    if (!d.empty()) {
      o << "<path class=\"boundary\" data-requirement=\"" << escape_html(spec.slacks[j].name)
        << "\" d=\"" << d << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n";
    }
    ly += 18;
    o << "<line x1=\"" << num(kLeft + pw + 12) << "\" x2=\"" << num(kLeft + pw + 26) << "\" y1=\""
      << num(ly + 5) << "\" y2=\"" << num(ly + 5) << "\" stroke=\"" << colour
      << "\" stroke-width=\"2\"/>\n<text x=\"" << num(kLeft + pw + 32) << "\" y=\"" << num(ly + 9)
      << "\">" << escape_html(spec.slacks[j].name) << "</text>\n";
  }
  ly += 18;
  o << "<line x1=\"" << num(kLeft + pw + 12) << "\" x2=\"" << num(kLeft + pw + 26) << "\" y1=\""
    << num(ly + 5) << "\" y2=\"" << num(ly + 5)
    << "\" stroke=\"#777\" stroke-dasharray=\"4 3\"/>\n<text x=\"" << num(kLeft + pw + 32)
    << "\" y=\"" << num(ly + 9) << "\">" << escape_html(spec.objective.name) << "</text>\n";
  if (spec.optimum) {
    const double cx = sx(spec.optimum->first), cy = sy(spec.optimum->second);
    o << "<circle class=\"optimum\" cx=\"" << num(cx) << "\" cy=\"" << num(cy)
      << "\" r=\"6\" fill=\"" << kOptimumColour << "\"/>\n"
      << "<text x=\"" << num(cx + 9) << "\" y=\"" << num(cy - 8) << "\">"
      << escape_html(spec.optimum_label) << "</text>\n";
    ly += 18;
    o << "<circle cx=\"" << num(kLeft + pw + 19) << "\" cy=\"" << num(ly + 5)
      << "\" r=\"5\" fill=\"" << kOptimumColour << "\"/>\n<text x=\"" << num(kLeft + pw + 32)
      << "\" y=\"" << num(ly + 9) << "\">optimum</text>\n";
  }
  o << "<rect x=\"" << num(kLeft) << "\" y=\"" << num(kTop) << "\" width=\"" << num(pw)
    << "\" height=\"" << num(ph) << "\" fill=\"none\" stroke=\"black\"/>\n"
    << "<text x=\"" << num(kLeft + pw / 2) << "\" y=\"" << num(kHeight - 14)
    << "\" text-anchor=\"middle\">" << escape_html(spec.x_label) << "</text>\n"
    << "<text transform=\"translate(18," << num(kTop + ph / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">" << escape_html(spec.y_label) << "</text>\n"
    << "</svg>\n";
  return o.str();
}

}  // namespace terramech::io
