#pragma once
/// @file svg_plot.hpp
/// Line plots as self-contained SVG: axes with ticks and units, grid, one polyline per series
/// (broken where a point is not valid), and a legend.

#include <string>
#include <vector>

#include "terramech/report/report.hpp"  // CurvePoint

namespace terramech::io {

struct PlotSeries {
  std::string name;
  std::vector<CurvePoint> points;
  bool markers = false;  ///< draw each valid point as a circle (measured data), not a line
};

struct PlotSpec {
  std::string title;
  std::string x_label;  ///< with unit, e.g. "slip [-]"
  std::string y_label;
  std::vector<PlotSeries> series;
};

/// The plot as an `<svg>` element.
[[nodiscard]] std::string svg_plot(const PlotSpec& spec);

/// Escapes `&`, `<`, `>` and `"` for HTML and SVG text.
[[nodiscard]] std::string escape_html(const std::string& s);

}  // namespace terramech::io
