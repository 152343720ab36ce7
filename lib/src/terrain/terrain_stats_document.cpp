#include "terramech/terrain/terrain_stats_document.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "terramech/io/format.hpp"
#include "terramech/io/roundoff.hpp"
#include "terramech/units/angle.hpp"

namespace terramech {
namespace {

// (observed - expected) / sqrt(expected): the bin's Poisson z-score.
double z_score(const SizeBin& b) {
  return b.expected > 0.0 ? (static_cast<double>(b.observed) - b.expected) / std::sqrt(b.expected)
                          : 0.0;
}

}  // namespace

std::string terrain_stats_text(const std::string& dem, const TerrainStatistics& s,
                               const std::vector<CountedFeatures>& counted) {
  const GridGeometry& g = s.geometry;
  // Heights below round-off of the surface's own scale (its largest height from 0 or its rms)
  // show as 0: a zero-mean surface has mean 0 m, not -1.511e-17 m. A DEM file holds Float32
  // heights, whose resolution is Float32's epsilon of that scale: the text shows nothing finer.
  const double scale = std::max({std::abs(s.min_height), std::abs(s.max_height), s.rms_height});
  const auto height = [scale](double v) {
    return format_number(
        without_roundoff(v, scale, static_cast<double>(std::numeric_limits<float>::epsilon())));
  };
  std::ostringstream t;
  t << "terramech terrain stats: " << dem << "\n"
    << "  size          " << format_number(g.width()) << " m x " << format_number(g.height())
    << " m (" << g.columns << " x " << g.rows << " cells of " << format_number(g.cell_x) << " m x "
    << format_number(g.cell_y) << " m)\n";
  if (s.nodata_cells > 0) {
    t << "  nodata        " << s.nodata_cells << " cells ("
      << format_number(100.0 * static_cast<double>(s.nodata_cells) / static_cast<double>(g.cells()),
                       3)
      << " %), left out of every statistic\n";
  }
  t << "  heights       " << height(s.min_height) << " to " << height(s.max_height) << " m, mean "
    << height(s.mean_height) << " m\n"
    << "  rms height    " << height(s.rms_height) << " m (about the mean plane)\n"
    << "  Hurst         "
    << (s.hurst ? format_number(*s.hurst, 3) + " (variogram over " +
                      format_number(s.hurst_lag_min) + " to " + format_number(s.hurst_lag_max) +
                      " m; fractal dimension " + format_number(3.0 - *s.hurst, 3) + ")"
                : "not estimated: " + s.hurst_missing)
    << "\n"
    << "  slope over " << format_number(s.slope_baseline) << " m: P50 "
    << format_number(s.slope_p50 * units::kDegreesPerRadian, 3) << " deg, P95 "
    << format_number(s.slope_p95 * units::kDegreesPerRadian, 3) << " deg, max "
    << format_number(s.slope_max * units::kDegreesPerRadian, 3) << " deg"
    << (s.slope_baseline_shortened
            ? " (the default baseline, 1 m or two cells, shortened to half the DEM's shorter side)"
            : "")
    << "\n"
    << "  roughness (RMS height difference at lag):\n";
  for (const auto& r : s.roughness) {
    t << "    " << r.axis << "  " << format_number(r.lag)
      << " m: " << format_number(r.rms_difference) << " m\n";
  }
  for (const CountedFeatures& c : counted) {
    t << "  " << c.what << ": " << c.total;
    if (c.bins.empty()) {
      t << " (the list records no law to count against)\n";
      continue;
    }
    t << " against " << c.law << "\n"
      << "    diameter [m]       observed  expected  (obs-exp)/sqrt(exp)\n";
    for (const SizeBin& b : c.bins) {
      t << fmt::format("    {:7.3g} to {:<7.3g} {:9} {:9.1f} {:8.2f}\n", b.d_min, b.d_max,
                       b.observed, b.expected, z_score(b));
    }
  }
  return t.str();
}

json::Value terrain_stats_json(const std::string& dem, const TerrainStatistics& s,
                               const std::vector<CountedFeatures>& counted) {
  const GridGeometry& g = s.geometry;
  json::Array roughness;
  for (const auto& r : s.roughness) {
    roughness.push_back(json::Object{
        {"axis", std::string(1, r.axis)}, {"lag", r.lag}, {"rms_difference", r.rms_difference}});
  }
  json::Object out{{"dem", dem},
                   {"columns", g.columns},
                   {"rows", g.rows},
                   {"cell_x", g.cell_x},
                   {"cell_y", g.cell_y},
                   {"x_min", g.x_min},
                   {"y_max", g.y_max},
                   {"width", g.width()},
                   {"height", g.height()},
                   {"nodata_cells", s.nodata_cells},
                   {"min_height", s.min_height},
                   {"max_height", s.max_height},
                   {"mean_height", s.mean_height},
                   {"rms_height", s.rms_height},
                   {"hurst", s.hurst ? json::Value(*s.hurst) : json::Value(nullptr)},
                   {"hurst_missing", s.hurst ? json::Value(nullptr) : json::Value(s.hurst_missing)},
                   // The fit's lag range; null with no estimate (it may be empty, min > max).
                   {"hurst_lag_min", s.hurst ? json::Value(s.hurst_lag_min) : json::Value(nullptr)},
                   {"hurst_lag_max", s.hurst ? json::Value(s.hurst_lag_max) : json::Value(nullptr)},
                   {"slope_baseline", s.slope_baseline},
                   {"slope_p50", s.slope_p50},
                   {"slope_p95", s.slope_p95},
                   {"slope_max", s.slope_max},
                   {"roughness", std::move(roughness)}};
  for (const CountedFeatures& c : counted) {
    json::Array bins;
    for (const SizeBin& b : c.bins) {
      bins.push_back(json::Object{{"d_min", b.d_min},
                                  {"d_max", b.d_max},
                                  {"observed", b.observed},
                                  {"expected", b.expected}});
    }
    out.emplace_back(
        c.what, json::Object{{"count", c.total},
                             {"law", c.law.empty() ? json::Value(nullptr) : json::Value(c.law)},
                             {"bins", std::move(bins)}});
  }
  return json::Value(std::move(out));
}

std::string terrain_stats_csv(const TerrainStatistics& s,
                              const std::vector<CountedFeatures>& counted) {
  std::string csv = "quantity,value,unit\n";
  const auto add = [&](const std::string& key, double v, const char* unit) {
    csv += key + "," + json::number(v) + "," + unit + "\n";
  };
  add("width", s.geometry.width(), "m");
  add("height", s.geometry.height(), "m");
  add("cell_x", s.geometry.cell_x, "m");
  add("cell_y", s.geometry.cell_y, "m");
  add("nodata_cells", static_cast<double>(s.nodata_cells), "1");
  add("rms_height", s.rms_height, "m");
  if (s.hurst) add("hurst", *s.hurst, "1");  // no row when it is not estimated
  add("slope_baseline", s.slope_baseline, "m");
  add("slope_p50", s.slope_p50 * units::kDegreesPerRadian, "deg");
  add("slope_p95", s.slope_p95 * units::kDegreesPerRadian, "deg");
  add("slope_max", s.slope_max * units::kDegreesPerRadian, "deg");
  for (const auto& r : s.roughness) {
    add(std::string("roughness_") + r.axis + "_" + json::number(r.lag) + "m", r.rms_difference,
        "m");
  }
  for (const CountedFeatures& c : counted) {
    for (const SizeBin& b : c.bins) {
      const std::string bin =
          c.what + "_" + json::number(b.d_min) + "m_to_" + json::number(b.d_max) + "m";
      add(bin + "_observed", static_cast<double>(b.observed), "1");
      add(bin + "_expected", b.expected, "1");
    }
  }
  return csv;
}

}  // namespace terramech
