#include "terramech/io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "io/svg_axes.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/palette.hpp"

namespace terramech::io {
namespace {

using detail::nice_step;
using detail::num;
using detail::tick_label;

const char* const kDashes[] = {"", "8 4", "2 3"};

// `text` broken at spaces into lines of at most `width` characters (a longer word stands alone).
std::vector<std::string> wrapped(const std::string& text, std::size_t width) {
  std::vector<std::string> lines;
  std::string line, word;
  const auto put = [&] {
    if (word.empty()) return;
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    word.clear();
  };
  for (const char c : text) {
    if (c == ' ') {
      put();
    } else {
      word += c;
    }
  }
  put();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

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

namespace {

// One axis in plotting units (log10 of the value on a logarithmic axis): its range, the
// labelled ticks and, on a logarithmic axis, the unlabelled minor grid lines.
struct Axis {
  bool log = false;
  double lo = 0.0, hi = 1.0;
  std::vector<double> ticks;
  std::vector<std::string> labels;
  std::vector<double> minor;

  [[nodiscard]] double t(double v) const { return log ? std::log10(v) : v; }
};

// A logarithmic axis over [lo, hi] (log10 units), widened to whole decades. Decades are
// labelled; over a single decade 2 and 5 are labelled too.
Axis log_axis(double lo, double hi) {
  Axis a;
  a.log = true;
  a.lo = std::floor(lo + 1e-9);
  a.hi = std::ceil(hi - 1e-9);
  if (a.hi <= a.lo) a.hi = a.lo + 1.0;
  const bool one_decade = a.hi - a.lo < 1.5;
  for (double k = a.lo; k <= a.hi + 1e-9; k += 1.0) {
    for (int m = 1; m <= 9; ++m) {
      const double at = k + std::log10(static_cast<double>(m));
      if (at > a.hi + 1e-9) break;
      const std::string label = format_number(static_cast<double>(m) * std::pow(10.0, k), 6);
      if (m == 1 || (one_decade && (m == 2 || m == 5))) {
        a.ticks.push_back(at);
        a.labels.push_back(label);
      } else if (a.hi - a.lo <= 6.5) {
        a.minor.push_back(at);
      }
    }
  }
  return a;
}

// A linear axis: exactly [lo, hi] (`round` widens it to whole tick steps), ticks at a nice step.
Axis linear_axis(double lo, double hi, int target, bool round) {
  Axis a;
  const double step = nice_step(hi - lo, target);
  a.lo = round ? std::floor(lo / step) * step : lo;
  a.hi = round ? std::ceil(hi / step) * step : hi;
  for (const double v : detail::ticks(a.lo, a.hi, step)) {
    a.ticks.push_back(v);
    a.labels.push_back(tick_label(v, step));
  }
  return a;
}

}  // namespace

std::string svg_plot(const PlotSpec& spec) {
  // The frame is 540 x 300 px, right of the tick labels. A legend (the series with a name) stands
  // in a column to the right of the frame, outside the data, and the figure grows down to hold
  // every entry.
  constexpr double kRight = 20, kBottom = 60, kFrameWidth = 540;
  constexpr double kFrameHeight = 300;
  constexpr std::size_t kLegendCharacters = 24;
  const auto valid = [&](const CurvePoint& p) {
    return p.valid && std::isfinite(p.x) && std::isfinite(p.y) && (!spec.log_x || p.x > 0.0) &&
           (!spec.log_y || p.y > 0.0);
  };
  const auto tx = [&](double v) { return spec.log_x ? std::log10(v) : v; };
  const auto ty = [&](double v) { return spec.log_y ? std::log10(v) : v; };
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  for (const auto& s : spec.series) {
    const bool bars = s.bar_width > 0.0 && !spec.log_x && !spec.log_y;
    for (const auto& p : s.points) {
      if (!valid(p)) continue;
      const double half = bars ? 0.5 * s.bar_width : 0.0;
      x_min = std::min(x_min, tx(p.x) - half);
      x_max = std::max(x_max, tx(p.x) + half);
      y_min = std::min(y_min, ty(p.y));
      y_max = std::max(y_max, ty(p.y));
      if (bars) y_min = std::min(y_min, 0.0);
    }
    for (const auto* band : {&s.band_low, &s.band_high, &s.marks}) {
      for (const auto& p : *band) {
        if (!valid(p)) continue;
        x_min = std::min(x_min, tx(p.x));
        x_max = std::max(x_max, tx(p.x));
        y_min = std::min(y_min, ty(p.y));
        y_max = std::max(y_max, ty(p.y));
      }
    }
  }
  const bool empty = !(x_max >= x_min);
  if (!empty) {
    for (const double v : spec.y_span) {
      if (!std::isfinite(v) || (spec.log_y && !(v > 0.0))) continue;
      y_min = std::min(y_min, ty(v));
      y_max = std::max(y_max, ty(v));
    }
  }
  if (empty) {
    x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  }
  if (x_max == x_min) x_max = x_min + 1.0;
  if (y_max == y_min) {
    y_min -= spec.log_y ? 0.0 : 1.0;
    y_max += 1.0;
  }
  const Axis xa = spec.log_x ? log_axis(x_min, x_max) : linear_axis(x_min, x_max, 8, false);
  const Axis ya = spec.log_y ? log_axis(y_min, y_max) : linear_axis(y_min, y_max, 6, true);
  // The left margin holds the widest tick label (about 7.2 px a character) and, left of it, the
  // y axis's title: at least 80 px.
  std::size_t tick_characters = 0;
  for (const auto& label : ya.labels)
    tick_characters = std::max(tick_characters, label.size());
  const double frame_left = std::max(80.0, 36.0 + 7.2 * static_cast<double>(tick_characters));
  const double y_title_x = frame_left - 16.0 - 7.2 * static_cast<double>(tick_characters);
  // The legend's entries, each name wrapped to 24 characters (a longer word stands alone), and
  // the column they need: a 25 px line sample, 5 px, then the text at about 7.2 px a character
  // of 12 px sans-serif (DejaVu Sans averages 6.6 over lower-case letters and digits).
  std::vector<std::vector<std::string>> legend_lines;
  double legend_height = 0.0;
  std::size_t legend_characters = 0;
  for (const auto& s : spec.series) {
    legend_lines.push_back(!spec.legend || s.name.empty() ? std::vector<std::string>{}
                                                          : wrapped(s.name, kLegendCharacters));
    for (const auto& line : legend_lines.back())
      legend_characters = std::max(legend_characters, line.size());
    if (!legend_lines.back().empty())
      legend_height += 18.0 + 14.0 * static_cast<double>(legend_lines.back().size() - 1);
  }
  const double legend_column =
      legend_characters > 0 ? 30.0 + 7.2 * static_cast<double>(legend_characters) + 15.0 : 0.0;
  const double width = frame_left + kFrameWidth + kRight + legend_column;
  // The title (15 px, about 8.5 px a character) wrapped to the figure's width; each line after
  // the first moves the frame down.
  const std::vector<std::string> title_lines =
      wrapped(spec.title, static_cast<std::size_t>((width - 20.0) / 8.5));
  const double top =
      40.0 + 18.0 * static_cast<double>(title_lines.empty() ? 0 : title_lines.size() - 1);
  const double height = std::max(top + kFrameHeight + kBottom, top + 14.0 + legend_height);
  const double pw = kFrameWidth;
  const double ph = kFrameHeight;
  // Screen coordinates of plotting units.
  auto sx = [&](double x) { return frame_left + (x - xa.lo) / (xa.hi - xa.lo) * pw; };
  auto sy = [&](double y) { return top + (ya.hi - y) / (ya.hi - ya.lo) * ph; };

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" << num(width)
    << "\" height=\"" << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect x=\"0\" y=\"0\" width=\"" << num(width) << "\" height=\"" << num(height)
    << "\" fill=\"white\"/>\n";
  o << "<text class=\"title\" x=\"" << num(width / 2)
    << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">";
  for (std::size_t i = 0; i < title_lines.size(); ++i) {
    o << "<tspan x=\"" << num(width / 2) << "\"" << (i > 0 ? " dy=\"18\"" : "") << ">"
      << escape_html(title_lines[i]) << "</tspan>";
  }
  o << "</text>\n";
  // Grid and ticks.
  for (const double y : ya.minor) {
    o << "<line x1=\"" << num(frame_left) << "\" x2=\"" << num(frame_left + pw) << "\" y1=\""
      << num(sy(y)) << "\" y2=\"" << num(sy(y)) << "\" stroke=\"#f0f0f0\"/>\n";
  }
  for (const double x : xa.minor) {
    o << "<line x1=\"" << num(sx(x)) << "\" x2=\"" << num(sx(x)) << "\" y1=\"" << num(top)
      << "\" y2=\"" << num(top + ph) << "\" stroke=\"#f0f0f0\"/>\n";
  }
  const double y_span = ya.hi - ya.lo;
  for (std::size_t k = 0; k < ya.ticks.size(); ++k) {
    const double y = ya.ticks[k];
    const bool zero = !ya.log && std::abs(y) < 1e-12 * y_span;
    o << "<line x1=\"" << num(frame_left) << "\" x2=\"" << num(frame_left + pw) << "\" y1=\""
      << num(sy(y)) << "\" y2=\"" << num(sy(y)) << "\" stroke=\"" << (zero ? "#888" : "#ddd")
      << "\"/>\n";
    o << "<text x=\"" << num(frame_left - 6) << "\" y=\"" << num(sy(y) + 4)
      << "\" text-anchor=\"end\">" << ya.labels[k] << "</text>\n";
  }
  for (std::size_t k = 0; k < xa.ticks.size(); ++k) {
    const double x = xa.ticks[k];
    o << "<line x1=\"" << num(sx(x)) << "\" x2=\"" << num(sx(x)) << "\" y1=\"" << num(top)
      << "\" y2=\"" << num(top + ph) << "\" stroke=\"#ddd\"/>\n";
    o << "<text x=\"" << num(sx(x)) << "\" y=\"" << num(top + ph + 18)
      << "\" text-anchor=\"middle\">" << xa.labels[k] << "</text>\n";
  }
  o << "<rect class=\"frame\" x=\"" << num(frame_left) << "\" y=\"" << num(top) << "\" width=\""
    << num(pw) << "\" height=\"" << num(ph) << "\" fill=\"none\" stroke=\"black\"/>\n";
  o << "<text x=\"" << num(frame_left + pw / 2) << "\" y=\"" << num(top + ph + kBottom - 14)
    << "\" text-anchor=\"middle\">" << escape_html(spec.x_label) << "</text>\n";
  o << "<text transform=\"translate(" << num(y_title_x) << "," << num(top + ph / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">" << escape_html(spec.y_label) << "</text>\n";
  // Series: bars, markers, or a polyline per run of valid points.
  double legend_y = top + 14;
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const auto& s = spec.series[k];
    const char* colour = kSeriesColours[k % kSeriesColours.size()];
    const char* dash = kDashes[std::min(k / kSeriesColours.size(), std::size(kDashes) - 1)];
    const std::string dash_attribute =
        *dash != 0 ? std::string(" stroke-dasharray=\"") + dash + "\"" : std::string();
    const bool bars = s.bar_width > 0.0 && !spec.log_x && !spec.log_y;
    // The band: one polygon per run of points where both edges are valid.
    const std::size_t band = std::min(s.band_low.size(), s.band_high.size());
    for (std::size_t i = 0; i < band;) {
      std::size_t j = i;
      while (j < band && valid(s.band_low[j]) && valid(s.band_high[j]))
        ++j;
      if (j > i) {
        std::string edge;
        for (std::size_t m = i; m < j; ++m)
          edge += num(sx(tx(s.band_high[m].x))) + "," + num(sy(ty(s.band_high[m].y))) + " ";
        for (std::size_t m = j; m-- > i;)
          edge += num(sx(tx(s.band_low[m].x))) + "," + num(sy(ty(s.band_low[m].y))) + " ";
        o << "<polygon class=\"band\" data-series=\"" << escape_html(s.name) << "\" fill=\""
          << colour << "\" fill-opacity=\"0.2\" stroke=\"none\" points=\"" << edge << "\"/>\n";
      }
      i = std::max(j, i + 1);
    }
    std::string points;
    auto flush = [&] {
      if (!points.empty()) {
        o << "<polyline class=\"series\" data-series=\"" << escape_html(s.name)
          << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\"" << dash_attribute
          << " points=\"" << points << "\"/>\n";
      }
      points.clear();
    };
    for (const auto& p : s.points) {
      if (!valid(p)) {
        flush();
        continue;
      }
      const double x = sx(tx(p.x));
      const double y = sy(ty(p.y));
      if (bars) {
        const double base = sy(std::max(ya.lo, 0.0));
        const double left = sx(p.x - 0.5 * s.bar_width);
        const double right = sx(p.x + 0.5 * s.bar_width);
        o << "<rect class=\"bar\" data-series=\"" << escape_html(s.name) << "\" x=\"" << num(left)
          << "\" y=\"" << num(std::min(y, base)) << "\" width=\"" << num(right - left)
          << "\" height=\"" << num(std::abs(base - y)) << "\" fill=\"" << colour
          << "\" stroke=\"white\" stroke-width=\"0.5\"/>\n";
        continue;
      }
      if (s.markers) {
        o << "<circle class=\"marker\" data-series=\"" << escape_html(s.name) << "\" cx=\""
          << num(x) << "\" cy=\"" << num(y) << "\" r=\"4\" fill=\"" << colour << "\"/>\n";
        continue;
      }
      points += num(x) + "," + num(y) + " ";
    }
    flush();
    // Marked points: open circles in the series' colour, over its line.
    for (const auto& p : s.marks) {
      if (!valid(p)) continue;
      o << "<circle class=\"mark\" data-series=\"" << escape_html(s.name) << "\" cx=\""
        << num(sx(tx(p.x))) << "\" cy=\"" << num(sy(ty(p.y))) << "\" r=\"5\" fill=\"white\" "
        << "stroke=\"" << colour << "\" stroke-width=\"2\"/>\n";
    }
    // Legend entry, right of the frame, its name wrapped to the column's width.
    const std::vector<std::string>& lines = legend_lines[k];
    if (lines.empty()) continue;
    const double lx = frame_left + pw + kRight;
    const double ly = legend_y;
    o << "<line x1=\"" << num(lx) << "\" x2=\"" << num(lx + 25) << "\" y1=\"" << num(ly - 4)
      << "\" y2=\"" << num(ly - 4) << "\" stroke=\"" << colour << "\" stroke-width=\"2\""
      << dash_attribute << "/>\n";
    o << "<text class=\"legend\" x=\"" << num(lx + 30) << "\" y=\"" << num(ly) << "\">";
    for (std::size_t i = 0; i < lines.size(); ++i) {
      o << "<tspan x=\"" << num(lx + 30) << "\"" << (i > 0 ? " dy=\"14\"" : "") << ">"
        << escape_html(lines[i]) << "</tspan>";
    }
    o << "</text>\n";
    legend_y += 18 + 14 * static_cast<double>(lines.size() - 1);
  }
  if (empty) {
    o << "<text x=\"" << num(frame_left + pw / 2) << "\" y=\"" << num(top + ph / 2)
      << "\" text-anchor=\"middle\">" << escape_html(spec.empty_note) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace terramech::io
