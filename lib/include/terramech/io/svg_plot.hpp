#pragma once
/// @file svg_plot.hpp
/// Line plots as self-contained SVG: axes with ticks and units, grid, one polyline per series
/// (broken where a point is not valid), and a legend in a column right of the frame, outside
/// the data (the figure grows down to hold every entry). Either axis may be logarithmic, and a
/// series may be drawn as bars (a histogram).

#include <string>
#include <vector>

#include "terramech/io/curve_point.hpp"

namespace terramech::io {

struct PlotSeries {
  std::string name;  ///< the legend's entry (none when empty)
  std::vector<CurvePoint> points;
  bool markers = false;  ///< draw each valid point as a circle (measured data), not a line
  /// > 0: draw each valid point as a bar from 0 to y, `bar_width` wide (in x units) and
  /// centred on x (a histogram: x the bin centre, y its count); linear y axis only.
  double bar_width = 0.0;
  /// When not empty: a band shaded in the series' colour between `band_low` and `band_high`
  /// (points at the same x as each other), broken where either is not valid.
  std::vector<CurvePoint> band_low{};
  std::vector<CurvePoint> band_high{};
  /// Points marked with open circles in the series' colour (e.g. the entry, maximum-stress and
  /// exit angles on a stress curve).
  std::vector<CurvePoint> marks{};
};

struct PlotSpec {
  std::string title;
  std::string x_label;  ///< with unit, e.g. "slip [-]"
  std::string y_label;
  std::vector<PlotSeries> series;
  /// Logarithmic axes, in whole decades: points with a coordinate <= 0 there are not valid.
  bool log_x = false;
  bool log_y = false;
  /// Values the y axis spans besides the points' (finite ones; on a logarithmic axis positive
  /// ones): small multiples share one y range by giving each the range of all.
  std::vector<double> y_span{};
  /// false: no legend, for a plot whose title names its one series.
  bool legend = true;
  /// Shown in place of the series when no point is valid.
  std::string empty_note = "no data: no operating point exists";
};

/// The plot as an `<svg>` element.
[[nodiscard]] std::string svg_plot(const PlotSpec& spec);

/// Escapes `&`, `<`, `>` and `"` for HTML and SVG text.
[[nodiscard]] std::string escape_html(const std::string& s);

}  // namespace terramech::io
