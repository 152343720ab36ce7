#include "terramech/terrain/render_page.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "terramech/io/base64.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/html_page.hpp"
#include "terramech/io/scene_view.hpp"
#include "terramech/terrain/craters.hpp"
#include "terramech/terrain/hillshade.hpp"
#include "terramech/terrain/raster_io.hpp"
#include "terramech/terrain/rock_field.hpp"
#include "terramech/terrain/scene_terrain.hpp"
#include "terramech/units/angle.hpp"

namespace terramech {
namespace {

// The longer side of the relief on the HTML page [pixels].
constexpr std::size_t kPageImageSide = 1024;

using io::escape_html;

// A histogram of `values` in bins `width` wide from `lo`, as bars at the bin centres.
io::PlotSeries histogram(const std::string& name, const std::vector<double>& values, double lo,
                         double width, std::size_t bins) {
  std::vector<double> counts(bins, 0.0);
  for (const double v : values) {
    if (std::isnan(v)) continue;  // a hole
    const double at = std::floor((v - lo) / width);
    const auto k = static_cast<std::size_t>(std::clamp(at, 0.0, static_cast<double>(bins - 1)));
    counts[k] += 1.0;
  }
  io::PlotSeries s{name, {}};
  s.bar_width = width;
  for (std::size_t k = 0; k < bins; ++k) {
    s.points.push_back({lo + (static_cast<double>(k) + 0.5) * width, counts[k], true});
  }
  return s;
}

io::PlotSpec height_plot(const HeightGrid& dem, const TerrainStatistics& s) {
  constexpr std::size_t kBins = 40;
  const double span = s.max_height - s.min_height;
  const double width = span > 0.0 ? span / kBins : std::max(1e-3, 1e-3 * std::abs(s.min_height));
  const std::size_t bins = span > 0.0 ? kBins : 1;
  const double lo = span > 0.0 ? s.min_height : s.min_height - 0.5 * width;
  io::PlotSpec p{"Height distribution", "height [m]", "cells [-]", {}};
  p.series.push_back(
      histogram("cells per " + format_number(width, 3) + " m", dem.heights, lo, width, bins));
  return p;
}

io::PlotSpec slope_plot(const HeightGrid& dem, const TerrainStatistics& s) {
  const std::vector<float> slopes = slope_map(dem, s.slope_baseline);
  std::vector<double> degrees;
  degrees.reserve(slopes.size());
  for (const float v : slopes)
    if (!std::isnan(v)) degrees.push_back(static_cast<double>(v) * units::kDegreesPerRadian);
  const double top = s.slope_max * units::kDegreesPerRadian;
  double width = 10.0;
  for (const double w : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0}) {
    if (top / w <= 45.0) {
      width = w;
      break;
    }
  }
  const auto bins = static_cast<std::size_t>(std::max(1.0, std::ceil(top / width + 1e-9)));
  io::PlotSpec p{"Slope distribution (over " + format_number(s.slope_baseline) + " m)",
                 "slope [deg]",
                 "cells [-]",
                 {}};
  p.series.push_back(
      histogram("cells per " + format_number(width) + " deg", degrees, 0.0, width, bins));
  return p;
}

io::PlotSpec variogram_plot(const TerrainStatistics& s) {
  io::PlotSpec p{
      "Variogram: RMS height difference against lag", "lag L [m]", "RMS height difference [m]", {}};
  p.log_x = p.log_y = true;
  p.empty_note = "no data: the DEM is flat";
  io::PlotSeries x{"along x (rows)", {}, true};
  io::PlotSeries y{"along y (columns)", {}, true};
  double su = 0.0, sv = 0.0;
  int n = 0;
  for (const auto& r : s.roughness) {
    (r.axis == 'x' ? x : y).points.push_back({r.lag, r.rms_difference, r.rms_difference > 0.0});
    // The points terrain_statistics fits: the line of slope H through their centroid is the
    // least-squares fit of ln(RMS difference) = H ln L + const.
    if (r.lag >= s.hurst_lag_min * (1 - 1e-9) && r.lag <= s.hurst_lag_max &&
        r.rms_difference > 0.0) {
      su += std::log(r.lag);
      sv += std::log(r.rms_difference);
      ++n;
    }
  }
  p.series.push_back(std::move(x));
  p.series.push_back(std::move(y));
  if (n >= 2 && s.hurst) {
    const double u0 = su / n, v0 = sv / n;
    const auto at = [&](double lag) { return std::exp(v0 + *s.hurst * (std::log(lag) - u0)); };
    io::PlotSeries fit{"fit H = " + format_number(*s.hurst, 3) + " (" +
                           format_number(s.hurst_lag_min) + " to " +
                           format_number(s.hurst_lag_max) + " m)",
                       {}};
    fit.points = {{s.hurst_lag_min, at(s.hurst_lag_min), true},
                  {s.hurst_lag_max, at(s.hurst_lag_max), true}};
    p.series.push_back(std::move(fit));
  }
  return p;
}

// The cumulative size-frequency plot of a crater or rock list: observed N(>=D) per m^2 at
// ten diameters a decade, against the law's expected N(D <= diameter < d_max).
template <class Between>
io::PlotSpec sfd_plot(const std::string& what, const std::vector<double>& diameters,
                      const FeatureProvenance& provenance, double site_area, Between&& between,
                      bool has_law) {
  const std::string title = what == "craters" ? "Crater" : "Rock";
  io::PlotSpec p{title + " cumulative size-frequency", "diameter D [m]", "N(>=D) [1/m^2]", {}};
  p.log_x = p.log_y = true;
  p.empty_note = "no data: the list has no " + what;
  double d_min = provenance.d_min, d_max = provenance.d_max;
  if (!(d_min > 0.0 && d_max > d_min) && !diameters.empty()) {
    d_min = *std::min_element(diameters.begin(), diameters.end());
    d_max = *std::max_element(diameters.begin(), diameters.end()) * 1.0001;
  }
  const double area = provenance.area > 0.0 ? provenance.area : site_area;
  if (!(d_min > 0.0 && d_max > d_min) || !(area > 0.0)) return p;
  std::vector<double> sorted = diameters;
  std::sort(sorted.begin(), sorted.end());
  const double decades = std::log10(d_max / d_min);
  const auto steps = static_cast<std::size_t>(std::max(2.0, std::ceil(10.0 * decades)));
  io::PlotSeries observed{
      "observed (" + std::to_string(diameters.size()) + " " + what + ")", {}, true};
  for (std::size_t j = 0; j < steps; ++j) {
    const double d =
        d_min * std::pow(d_max / d_min, static_cast<double>(j) / static_cast<double>(steps));
    const auto larger = static_cast<double>(
        sorted.end() - std::lower_bound(sorted.begin(), sorted.end(), d * (1.0 - 1e-12)));
    observed.points.push_back({d, larger / area, larger > 0.0});
  }
  p.series.push_back(std::move(observed));
  if (has_law) {
    io::PlotSeries law{"law " + provenance.law + ", D to " + format_number(d_max) + " m", {}};
    const std::size_t fine = 4 * steps;
    for (std::size_t j = 0; j < fine; ++j) {
      const double d =
          d_min * std::pow(d_max / d_min, static_cast<double>(j) / static_cast<double>(fine));
      const double n = between(d, d_max);
      law.points.push_back({d, n, std::isfinite(n) && n > 0.0});
    }
    p.series.push_back(std::move(law));
  }
  return p;
}

std::string count_text(std::size_t count, const FeatureProvenance& pr) {
  std::string t = std::to_string(count);
  if (!pr.law.empty())
    t += " (law " + pr.law + ", " + format_number(pr.d_min) + " to " + format_number(pr.d_max) +
         " m";
  if (!pr.law.empty() && pr.area > 0.0) t += ", over " + format_number(pr.area) + " m^2";
  if (!pr.law.empty()) t += ")";
  return t;
}

void stat_row(std::ostringstream& o, const std::string& key, const std::string& name,
              const std::string& value) {
  o << "<tr data-quantity=\"" << key << "\"><th>" << escape_html(name) << "</th><td class=\"num\">"
    << escape_html(value) << "</td></tr>\n";
}

}  // namespace

PageFeatures crater_page_features(const CraterList& list, double site_area) {
  std::vector<double> d;
  for (const auto& k : list.craters)
    d.push_back(k.diameter);
  const bool has_law = !list.provenance.law.empty();
  const CraterLaw law = has_law ? parse_crater_law(list.provenance.law) : CraterLaw{};
  return {"craters", count_text(d.size(), list.provenance),
          sfd_plot(
              "craters", d, list.provenance, site_area,
              [&](double lo, double hi) { return craters_between(law, lo, hi); }, has_law)};
}

PageFeatures rock_page_features(const RockList& list, double site_area) {
  std::vector<double> d;
  for (const auto& r : list.rocks)
    d.push_back(r.diameter);
  const bool has_law = !list.provenance.law.empty();
  const RockSite site = has_law ? parse_rock_site(list.provenance.law) : RockSite{};
  return {"rocks", count_text(d.size(), list.provenance),
          sfd_plot(
              "rocks", d, list.provenance, site_area,
              [&](double lo, double hi) { return rocks_between(site, lo, hi); }, has_law)};
}

std::string render_page(const std::string& dem_name, const HeightGrid& dem,
                        const std::string& soil_map_name, const SoilMap* soils,
                        const TerrainStatistics& s, const std::vector<PageFeatures>& features) {
  const GridGeometry& g = dem.geometry;
  const std::size_t factor = downsample_factor(g, kPageImageSide);
  const HeightGrid small = downsample(dem, factor);
  SoilMap small_soils;
  if (soils != nullptr) small_soils = downsample(*soils, factor);
  const std::string png =
      encode_png_rgb(small.geometry.columns, small.geometry.rows,
                     shaded_rgb(small, soils != nullptr ? &small_soils : nullptr));
  const std::string title = std::filesystem::path(dem_name).filename().string();

  std::ostringstream o;
  o << io::html_page_start(title);
  o << "<h1>" << escape_html(title) << "</h1>\n";
  o << "<p>terramech terrain render: " << escape_html(dem_name);
  if (soils != nullptr) o << ", soils from " << escape_html(soil_map_name);
  o << "</p>\n";

  o << "<h2>Shaded relief</h2>\n<figure>\n<img class=\"relief\" width=\"" << small.geometry.columns
    << "\" height=\"" << small.geometry.rows << "\" alt=\"Shaded relief of " << escape_html(title)
    << "\" src=\"data:image/png;base64," << io::base64(png)
    << "\">\n<figcaption>Hillshade (Horn 1981), sun from azimuth 315 deg at 45 deg "
    << "altitude; north up; " << format_number(g.width()) << " m x " << format_number(g.height())
    << " m";
  if (factor > 1) {
    o << "; one pixel is the mean height of " << factor << " x " << factor << " cells";
  }
  o << ".</figcaption>\n</figure>\n";
  if (soils != nullptr) {
    std::vector<std::size_t> counts(soils->soils.size(), 0);
    for (const auto c : soils->cells)
      if (c < counts.size()) ++counts[c];
    o << "<table class=\"legend\">\n<caption>Soils (Okabe-Ito colours times the hillshade)"
      << "</caption>\n<tr><th>colour</th><th>soil</th><th>cells [%]</th></tr>\n";
    for (std::size_t k = 0; k < soils->soils.size(); ++k) {
      const std::string colour = io::css_colour(soil_colour(k));
      o << "<tr data-soil=\"" << escape_html(soils->soils[k])
        << "\"><td><span class=\"swatch\" style=\"background:" << colour << "\"></span> " << colour
        << "</td><td>" << escape_html(soils->soils[k]) << "</td><td class=\"num\">"
        << format_number(
               100.0 * static_cast<double>(counts[k]) / static_cast<double>(soils->cells.size()), 3)
        << "</td></tr>\n";
    }
    o << "</table>\n";
  }

  {
    io::Scene scene;
    scene.terrain = scene_terrain(dem, soils);
    scene.caption = "The site as a shaded mesh" +
                    std::string(soils != nullptr ? ", coloured by soil" : "") + ", " +
                    format_number(g.width()) + " m x " + format_number(g.height()) + " m.";
    o << io::scene_view_html(scene);
  }

  o << "<h2>Statistics</h2>\n<table class=\"stats\">\n<caption>As terramech terrain stats "
    << "prints them</caption>\n";
  stat_row(o, "size", "size",
           format_number(g.width()) + " m x " + format_number(g.height()) + " m");
  stat_row(o, "cells", "cells",
           std::to_string(g.columns) + " x " + std::to_string(g.rows) + " of " +
               format_number(g.cell_x) + " m x " + format_number(g.cell_y) + " m");
  if (s.nodata_cells > 0) {
    stat_row(o, "nodata", "nodata (holes, drawn magenta)",
             std::to_string(s.nodata_cells) + " cells, left out of every statistic");
  }
  stat_row(o, "heights", "heights",
           format_number(s.min_height) + " to " + format_number(s.max_height) + " m, mean " +
               format_number(s.mean_height) + " m");
  stat_row(o, "rms_height", "rms height (about the mean plane)",
           format_number(s.rms_height) + " m");
  if (s.hurst) {
    stat_row(o, "hurst", "Hurst exponent H", format_number(*s.hurst, 3));
    stat_row(o, "hurst_lags", "Hurst fit (variogram) over lags",
             format_number(s.hurst_lag_min) + " to " + format_number(s.hurst_lag_max) + " m");
    stat_row(o, "fractal_dimension", "fractal dimension 3 - H", format_number(3.0 - *s.hurst, 3));
  } else {
    stat_row(o, "hurst", "Hurst exponent H", "not estimated: " + s.hurst_missing);
  }
  const std::string over = " over " + format_number(s.slope_baseline) + " m";
  stat_row(o, "slope_p50", "slope P50" + over,
           format_number(s.slope_p50 * units::kDegreesPerRadian, 3) + " deg");
  stat_row(o, "slope_p95", "slope P95" + over,
           format_number(s.slope_p95 * units::kDegreesPerRadian, 3) + " deg");
  stat_row(o, "slope_max", "slope max" + over,
           format_number(s.slope_max * units::kDegreesPerRadian, 3) + " deg");
  for (const PageFeatures& f : features)
    stat_row(o, f.name, f.name, f.row);
  o << "</table>\n";

  o << "<h2>Plots</h2>\n<div class=\"plots\">\n"
    << io::svg_plot(height_plot(dem, s)) << io::svg_plot(variogram_plot(s))
    << io::svg_plot(slope_plot(dem, s));
  for (const PageFeatures& f : features)
    o << io::svg_plot(f.plot);
  o << "</div>\n" << io::html_page_end();
  return o.str();
}

}  // namespace terramech
