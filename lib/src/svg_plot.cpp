#include "terramech/io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "svg_axes.hpp"

namespace terramech::io {
namespace {

using detail::nice_step;
using detail::num;
using detail::tick_label;

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

}  // namespace

std::string escape_html(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string svg_plot(const PlotSpec& spec) {
  constexpr double kWidth = 640, kHeight = 400;
  constexpr double kLeft = 80, kRight = 20, kTop = 40, kBottom = 60;
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  for (const auto& s : spec.series) {
    for (const auto& p : s.points) {
      if (!p.valid) continue;
      x_min = std::min(x_min, p.x);
      x_max = std::max(x_max, p.x);
      y_min = std::min(y_min, p.y);
      y_max = std::max(y_max, p.y);
    }
  }
  const bool empty = !(x_max >= x_min);
  if (empty) {
    x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  }
  if (x_max == x_min) x_max = x_min + 1.0;
  if (y_max == y_min) {
    y_min -= 1.0;
    y_max += 1.0;
  }
  const double y_step = nice_step(y_max - y_min, 6);
  y_min = std::floor(y_min / y_step) * y_step;
  y_max = std::ceil(y_max / y_step) * y_step;
  const double x_step = nice_step(x_max - x_min, 8);
  const double pw = kWidth - kLeft - kRight;
  const double ph = kHeight - kTop - kBottom;
  auto sx = [&](double x) { return kLeft + (x - x_min) / (x_max - x_min) * pw; };
  auto sy = [&](double y) { return kTop + (y_max - y) / (y_max - y_min) * ph; };

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" << kWidth
    << "\" height=\"" << kHeight << "\" viewBox=\"0 0 " << kWidth << " " << kHeight
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect x=\"0\" y=\"0\" width=\"" << kWidth << "\" height=\"" << kHeight
    << "\" fill=\"white\"/>\n";
  o << "<text x=\"" << kWidth / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">"
    << escape_html(spec.title) << "</text>\n";
  // Grid and ticks.
  for (const double y : detail::ticks(y_min, y_max, y_step)) {
    o << "<line x1=\"" << num(kLeft) << "\" x2=\"" << num(kLeft + pw) << "\" y1=\"" << num(sy(y))
      << "\" y2=\"" << num(sy(y)) << "\" stroke=\""
      << (std::abs(y) < 1e-9 * y_step ? "#888" : "#ddd") << "\"/>\n";
    o << "<text x=\"" << num(kLeft - 6) << "\" y=\"" << num(sy(y) + 4) << "\" text-anchor=\"end\">"
      << tick_label(y, y_step) << "</text>\n";
  }
  for (const double x : detail::ticks(x_min, x_max, x_step)) {
    o << "<line x1=\"" << num(sx(x)) << "\" x2=\"" << num(sx(x)) << "\" y1=\"" << num(kTop)
      << "\" y2=\"" << num(kTop + ph) << "\" stroke=\"#ddd\"/>\n";
    o << "<text x=\"" << num(sx(x)) << "\" y=\"" << num(kTop + ph + 18)
      << "\" text-anchor=\"middle\">" << tick_label(x, x_step) << "</text>\n";
  }
  o << "<rect x=\"" << num(kLeft) << "\" y=\"" << num(kTop) << "\" width=\"" << num(pw)
    << "\" height=\"" << num(ph) << "\" fill=\"none\" stroke=\"black\"/>\n";
  o << "<text x=\"" << num(kLeft + pw / 2) << "\" y=\"" << num(kHeight - 14)
    << "\" text-anchor=\"middle\">" << escape_html(spec.x_label) << "</text>\n";
  o << "<text transform=\"translate(18," << num(kTop + ph / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">" << escape_html(spec.y_label) << "</text>\n";
  // Series: a polyline per run of valid points.
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const auto& s = spec.series[k];
    const char* colour = kColours[k % std::size(kColours)];
    std::string points;
    auto flush = [&] {
      if (!points.empty()) {
        o << "<polyline class=\"series\" data-series=\"" << escape_html(s.name)
          << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"" << points
          << "\"/>\n";
      }
      points.clear();
    };
    for (const auto& p : s.points) {
      if (!p.valid) {
        flush();
        continue;
      }
      if (s.markers) {
        o << "<circle class=\"marker\" data-series=\"" << escape_html(s.name) << "\" cx=\""
          << num(sx(p.x)) << "\" cy=\"" << num(sy(p.y)) << "\" r=\"4\" fill=\"" << colour
          << "\"/>\n";
        continue;
      }
      points += num(sx(p.x)) + "," + num(sy(p.y)) + " ";
    }
    flush();
    // Legend entry.
    const double ly = kTop + 14 + 18 * static_cast<double>(k);
    o << "<line x1=\"" << num(kLeft + pw - 170) << "\" x2=\"" << num(kLeft + pw - 145) << "\" y1=\""
      << num(ly - 4) << "\" y2=\"" << num(ly - 4) << "\" stroke=\"" << colour
      << "\" stroke-width=\"2\"/>\n";
    o << "<text class=\"legend\" x=\"" << num(kLeft + pw - 140) << "\" y=\"" << num(ly) << "\">"
      << escape_html(s.name) << "</text>\n";
  }
  if (empty) {
    o << "<text x=\"" << num(kLeft + pw / 2) << "\" y=\"" << num(kTop + ph / 2)
      << "\" text-anchor=\"middle\">no data: no operating point exists</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace terramech::io
