// `terramech terrain stats`: what a DEM is like, and its crater and rock lists against their
// laws.

#include <functional>
#include <optional>

#include "terramech/app/face.hpp"
#include "terramech/app/run_files.hpp"
#include "terramech/app/terrain.hpp"
#include "terramech/error.hpp"
#include "terramech/io/csv_context.hpp"
#include "terramech/io/format.hpp"
#include "terramech/terrain/feature_csv.hpp"
#include "terramech/terrain/raster_io.hpp"
#include "terramech/terrain/terrain_stats.hpp"
#include "terramech/terrain/terrain_stats_document.hpp"

namespace terramech::app {
namespace {

// A list's counts per size bin against `per_m2(lo, hi)`, the law's number per m^2 (when the
// list names its law).
CountedFeatures counted(const char* what, const FeatureProvenance& p, const std::vector<double>& d,
                        const std::function<double(double, double)>& per_m2) {
  CountedFeatures c{what, p.law, d.size(), {}};
  if (p.law.empty()) return c;
  c.bins =
      size_bins(d, p.d_min, p.d_max, [&](double lo, double hi) { return p.area * per_m2(lo, hi); });
  return c;
}

CountedFeatures count_craters(const std::string& path) {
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

CountedFeatures count_rocks(const std::string& path) {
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
  std::vector<CountedFeatures> counted;
  if (!o.craters_csv.empty()) counted.push_back(count_craters(o.craters_csv));
  if (!o.rocks_csv.empty()) counted.push_back(count_rocks(o.rocks_csv));
  if (format == "json") return document_in(format, terrain_stats_json(o.dem, s, counted), {});
  return document_in(format, {},
                     format == "csv" ? csv_context({"terramech terrain stats: " + o.dem}) +
                                           terrain_stats_csv(s, counted)
                                     : terrain_stats_text(o.dem, s, counted));
}

}  // namespace terramech::app
