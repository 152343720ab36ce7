// `terramech terrain stats`: what a DEM is like, and its crater and rock lists against their
// laws.

#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "terramech/app/face.hpp"
#include "terramech/app/run_files.hpp"
#include "terramech/app/terrain.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/json.hpp"
#include "terramech/terrain/feature_csv.hpp"
#include "terramech/terrain/raster_io.hpp"
#include "terramech/terrain/terrain_stats.hpp"

namespace terramech::app {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct Counted {
  std::string what;  // "craters", "rocks"
  std::string law;
  std::size_t total = 0;
  std::vector<SizeBin> bins;
};

// A list's counts per size bin against `per_m2(lo, hi)`, the law's number per m^2 (when the
// list names its law).
Counted counted(const char* what, const FeatureProvenance& p, const std::vector<double>& d,
                const std::function<double(double, double)>& per_m2) {
  Counted c{what, p.law, d.size(), {}};
  if (p.law.empty()) return c;
  c.bins =
      size_bins(d, p.d_min, p.d_max, [&](double lo, double hi) { return p.area * per_m2(lo, hi); });
  return c;
}

Counted count_craters(const std::string& path) {
  note_input(path);
  const CraterList list = read_craters_csv(path);
  std::vector<double> d;
  for (const auto& k : list.craters)
    d.push_back(k.diameter);
  std::optional<CraterLaw> law;
  if (!list.provenance.law.empty()) law = parse_crater_law(list.provenance.law);
  return counted("craters", list.provenance, d,
                 [&](double lo, double hi) { return craters_between(*law, lo, hi); });
}

Counted count_rocks(const std::string& path) {
  note_input(path);
  const RockList list = read_rocks_csv(path);
  std::vector<double> d;
  for (const auto& r : list.rocks)
    d.push_back(r.diameter);
  std::optional<RockSite> site;
  if (!list.provenance.law.empty()) site = parse_rock_site(list.provenance.law);
  return counted("rocks", list.provenance, d,
                 [&](double lo, double hi) { return rocks_between(*site, lo, hi); });
}

// (observed - expected) / sqrt(expected): the bin's Poisson z-score.
double z_score(const SizeBin& b) {
  return b.expected > 0.0 ? (static_cast<double>(b.observed) - b.expected) / std::sqrt(b.expected)
                          : 0.0;
}

std::string text_report(const std::string& dem, const TerrainStatistics& s,
                        const std::vector<Counted>& counted) {
  const GridGeometry& g = s.geometry;
  std::ostringstream t;
  t << "terramech terrain stats: " << dem << "\n"
    << "  size          " << format_number(g.width()) << " m x " << format_number(g.height())
    << " m (" << g.columns << " x " << g.rows << " cells of " << format_number(g.cell_x) << " m x "
    << format_number(g.cell_y) << " m)\n"
    << "  heights       " << format_number(s.min_height) << " to " << format_number(s.max_height)
    << " m, mean " << format_number(s.mean_height) << " m\n"
    << "  rms height    " << format_number(s.rms_height) << " m (about the mean plane)\n"
    << "  Hurst         " << format_number(s.hurst, 3) << " (variogram over "
    << format_number(s.hurst_lag_min) << " to " << format_number(s.hurst_lag_max)
    << " m; fractal dimension " << format_number(3.0 - s.hurst, 3) << ")\n"
    << "  slope over " << format_number(s.slope_baseline) << " m: P50 "
    << format_number(s.slope_p50 * kDeg, 3) << " deg, P95 " << format_number(s.slope_p95 * kDeg, 3)
    << " deg, max " << format_number(s.slope_max * kDeg, 3) << " deg"
    << (s.slope_baseline_shortened
            ? " (the default baseline, 1 m or two cells, shortened to half the DEM's shorter side)"
            : "")
    << "\n"
    << "  roughness (RMS height difference at lag):\n";
  for (const auto& r : s.roughness) {
    t << "    " << r.axis << "  " << format_number(r.lag)
      << " m: " << format_number(r.rms_difference) << " m\n";
  }
  for (const Counted& c : counted) {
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

json::Value json_report(const std::string& dem, const TerrainStatistics& s,
                        const std::vector<Counted>& counted) {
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
                   {"min_height", s.min_height},
                   {"max_height", s.max_height},
                   {"mean_height", s.mean_height},
                   {"rms_height", s.rms_height},
                   {"hurst", s.hurst},
                   {"hurst_lag_min", s.hurst_lag_min},
                   {"hurst_lag_max", s.hurst_lag_max},
                   {"slope_baseline", s.slope_baseline},
                   {"slope_p50", s.slope_p50},
                   {"slope_p95", s.slope_p95},
                   {"slope_max", s.slope_max},
                   {"roughness", std::move(roughness)}};
  for (const Counted& c : counted) {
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

std::string csv_report(const TerrainStatistics& s, const std::vector<Counted>& counted) {
  std::string csv = "quantity,value,unit\n";
  const auto add = [&](const std::string& key, double v, const char* unit) {
    csv += key + "," + json::number(v) + "," + unit + "\n";
  };
  add("width", s.geometry.width(), "m");
  add("height", s.geometry.height(), "m");
  add("cell_x", s.geometry.cell_x, "m");
  add("cell_y", s.geometry.cell_y, "m");
  add("rms_height", s.rms_height, "m");
  add("hurst", s.hurst, "1");
  add("slope_baseline", s.slope_baseline, "m");
  add("slope_p50", s.slope_p50 * kDeg, "deg");
  add("slope_p95", s.slope_p95 * kDeg, "deg");
  add("slope_max", s.slope_max * kDeg, "deg");
  for (const auto& r : s.roughness) {
    add(std::string("roughness_") + r.axis + "_" + json::number(r.lag) + "m", r.rms_difference,
        "m");
  }
  for (const Counted& c : counted) {
    for (const SizeBin& b : c.bins) {
      const std::string bin =
          c.what + "_" + json::number(b.d_min) + "m_to_" + json::number(b.d_max) + "m";
      add(bin + "_observed", static_cast<double>(b.observed), "1");
      add(bin + "_expected", b.expected, "1");
    }
  }
  return csv;
}

}  // namespace

Fields fields(TerrainStatsInputs& o) {
  return {{.name = "DEM",
           .kind = FieldKind::path,
           .target = &o.dem,
           .help = "The DEM (GeoTIFF, ESRI ASCII, PGM, or any GDAL raster)",
           .required = true},
          {.name = "craters_csv",
           .kind = FieldKind::path,
           .target = &o.craters_csv,
           .help = "Crater list to count against its law"},
          {.name = "rocks_csv",
           .kind = FieldKind::path,
           .target = &o.rocks_csv,
           .help = "Rock list to count against its law"},
          {.name = "baseline",
           .kind = FieldKind::quantity,
           .target = &o.baseline,
           .help = "Slope baseline (default 1 m, or two cells when they are larger; at most half "
                   "the DEM's shorter side)",
           .quantity = QuantityKind::length}};
}

Document terrain_stats(TerrainStatsInputs o, const std::string& format) {
  check(fields(o));
  if (!o.grid) note_input(o.dem);
  const HeightGrid dem = o.grid ? std::move(*o.grid) : read_dem(o.dem);
  const double baseline = o.baseline.empty() ? 0.0
                                             : option_in_range(spelled("--baseline"), o.baseline,
                                                               QuantityKind::length, 0.0, 1e6);
  if (baseline > max_slope_baseline(dem.geometry)) {
    throw InputError(
        spelled("baseline") + ": must be at most " +
        format_number(max_slope_baseline(dem.geometry)) + " m, half the shorter side of the DEM (" +
        format_number(dem.geometry.width()) + " m x " + format_number(dem.geometry.height()) +
        " m), got " + format_number(baseline) + " m");
  }
  const TerrainStatistics s = terrain_statistics(dem, baseline);
  std::vector<Counted> counted;
  if (!o.craters_csv.empty()) counted.push_back(count_craters(o.craters_csv));
  if (!o.rocks_csv.empty()) counted.push_back(count_rocks(o.rocks_csv));
  if (format == "json") return document_in(format, json_report(o.dem, s, counted), {});
  return document_in(format, {},
                     format == "csv" ? csv_report(s, counted) : text_report(o.dem, s, counted));
}

}  // namespace terramech::app
