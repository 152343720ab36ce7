#include "terramech/terrain/traversability_document.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>

#include "terramech/io/base64.hpp"
#include "terramech/io/format.hpp"
#include "terramech/io/html_page.hpp"
#include "terramech/io/palette.hpp"
#include "terramech/io/svg_plot.hpp"
#include "terramech/performance/evaluation_document.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/terrain/hillshade.hpp"
#include "terramech/units/angle.hpp"

namespace terramech {
namespace {

std::string verdict_word(CellVerdict v) {
  switch (v) {
    case CellVerdict::go:
      return "go";
    case CellVerdict::too_steep:
      return "too_steep";
    case CellVerdict::rock:
      return "rock";
    case CellVerdict::soil:
      return "soil";
    case CellVerdict::nodata:
      return "nodata";
  }
  return "go";
}

}  // namespace

TraversabilityTotals traversability_totals(const TraversabilityMap& map) {
  TraversabilityTotals t;
  t.go = map.count(CellVerdict::go);
  double cost_sum = 0.0;
  for (std::size_t i = 0; i < map.verdicts.size(); ++i) {
    if (map.verdicts[i] != CellVerdict::go) continue;
    cost_sum += map.energy_per_metre[i];
    t.max_energy_per_metre = std::max(t.max_energy_per_metre, map.energy_per_metre[i]);
  }
  t.mean_energy_per_metre = t.go > 0 ? cost_sum / static_cast<double>(t.go) : 0.0;
  t.traversable_fraction = static_cast<double>(t.go) / static_cast<double>(map.verdicts.size());
  return t;
}

json::Value traversability_json(const TraversabilityMap& map, const Vehicle& vehicle,
                                const TraversabilityOptions& options, const std::string& dem,
                                const json::Value& map_file) {
  const TraversabilityTotals totals = traversability_totals(map);
  json::Array soil_rows;
  for (const SoilLimits& l : map.soils) {
    soil_rows.push_back(
        json::Object{{"soil", l.soil}, {"level_ok", l.level_ok}, {"max_slope", l.max_slope}});
  }
  json::Object counts;
  for (const CellVerdict v : {CellVerdict::go, CellVerdict::too_steep, CellVerdict::rock,
                              CellVerdict::soil, CellVerdict::nodata}) {
    counts.emplace_back(verdict_word(v), map.count(v));  // integers (docs/json.md)
  }
  return json::Object{{"dem", dem},
                      {"map", map_file},
                      {"vehicle", vehicle.id},
                      {"model", wheel_model_name(effective_model(vehicle, options.performance))},
                      {"evaluation", evaluation_json(vehicle, options.performance)},
                      {"baseline", map.baseline},
                      {"max_rock_height", map.max_rock_height ? json::Value(*map.max_rock_height)
                                                              : json::Value(nullptr)},
                      {"rocks_too_tall", map.rocks_too_tall},
                      {"soils", std::move(soil_rows)},
                      {"cells", std::move(counts)},
                      {"traversable_fraction", totals.traversable_fraction},
                      {"mean_energy_per_metre", totals.mean_energy_per_metre},
                      {"max_energy_per_metre", totals.max_energy_per_metre}};
}

std::string traversability_text(const TraversabilityMap& map, const Vehicle& vehicle,
                                const TraversabilityOptions& options, const std::string& dem,
                                const std::string& map_file, bool rocks_listed) {
  const auto cells = static_cast<double>(map.verdicts.size());
  const TraversabilityTotals totals = traversability_totals(map);
  const std::size_t go = totals.go;
  const double cost_mean = totals.mean_energy_per_metre;
  const double cost_max = totals.max_energy_per_metre;
  std::ostringstream t;
  t << "terramech terrain traversability: " << vehicle.id << " on " << dem << " -> " << map_file
    << "\n"
    << "  slopes over " << format_number(map.baseline) << " m ("
    << wheel_model_name(effective_model(vehicle, options.performance)) << " model)\n";
  for (const SoilLimits& l : map.soils) {
    t << "  " << l.soil << ": "
      << (l.level_ok
              ? "maximum slope " + format_number(l.max_slope * units::kDegreesPerRadian, 3) + " deg"
              : std::string("cannot move on level ground"))
      << "\n";
  }
  if (map.max_rock_height) {
    t << "  negotiable rock height " << format_number(*map.max_rock_height) << " m";
    if (rocks_listed) t << "; " << map.rocks_too_tall << " listed rocks are taller";
    t << "\n";
  }
  t << "  go " << format_number(100.0 * static_cast<double>(go) / cells, 3)
    << " % of the cells; too steep " << map.count(CellVerdict::too_steep) << ", rocks "
    << map.count(CellVerdict::rock) << ", soil " << map.count(CellVerdict::soil);
  if (const std::size_t holes = map.count(CellVerdict::nodata); holes > 0)
    t << ", nodata " << holes;
  t << " cells\n";
  if (go > 0) {
    t << "  energy per metre over the go cells: mean " << format_number(cost_mean) << " J/m, max "
      << format_number(cost_max) << " J/m\n";
  }
  return t.str();
}

std::vector<RasterLayer> traversability_layers(const TraversabilityMap& map) {
  constexpr double kNoData = -1.0;
  std::vector<RasterLayer> layers(3);
  layers[0] = {"traversable", {}, false, std::nullopt};
  layers[1] = {"energy_per_metre", {}, false, kNoData};
  layers[2] = {"verdict", {}, false, std::nullopt};
  for (std::size_t i = 0; i < map.verdicts.size(); ++i) {
    const bool go = map.verdicts[i] == CellVerdict::go;
    layers[0].values.push_back(go ? 1.0 : 0.0);
    layers[1].values.push_back(go ? map.energy_per_metre[i] : kNoData);
    layers[2].values.push_back(static_cast<double>(map.verdicts[i]));
  }
  return layers;
}

std::array<std::uint8_t, 3> verdict_colour(CellVerdict v) {
  switch (v) {
    case CellVerdict::go:
      return cost_colour(0.5);
    case CellVerdict::too_steep:
      return {0xD5, 0x5E, 0x00};  // vermillion
    case CellVerdict::rock:
      return {0x20, 0x20, 0x20};
    case CellVerdict::soil:
      return {0xCC, 0x79, 0xA7};  // reddish purple
    case CellVerdict::nodata:
      return kNodataColour;
  }
  return kNodataColour;
}

std::array<std::uint8_t, 3> cost_colour(double u) {
  return io::viridis(u);
}

std::vector<std::uint8_t> traversability_rgb(const TraversabilityMap& map, const HeightGrid& dem) {
  if (!same_geometry(map.geometry, dem.geometry) || map.verdicts.size() != dem.heights.size()) {
    throw InputError("the traversability map's grid differs from its DEM's");
  }
  const std::vector<std::uint8_t> grey = hillshade(dem);
  const TraversabilityTotals totals = traversability_totals(map);
  double lo = totals.max_energy_per_metre;
  for (std::size_t i = 0; i < map.verdicts.size(); ++i)
    if (map.verdicts[i] == CellVerdict::go) lo = std::min(lo, map.energy_per_metre[i]);
  const double span = totals.max_energy_per_metre - lo;
  std::vector<std::uint8_t> rgb(3 * grey.size());
  for (std::size_t i = 0; i < grey.size(); ++i) {
    const CellVerdict v = map.verdicts[i];
    const auto colour = v == CellVerdict::go
                            ? cost_colour(span > 0.0 ? (map.energy_per_metre[i] - lo) / span : 0.5)
                            : verdict_colour(v);
    const double shade = v == CellVerdict::nodata ? 1.0 : 0.45 + 0.55 * grey[i] / 255.0;
    for (std::size_t c = 0; c < 3; ++c)
      rgb[3 * i + c] = static_cast<std::uint8_t>(std::lround(shade * colour[c]));
  }
  return rgb;
}

std::string traversability_page(const TraversabilityMap& map, const HeightGrid& dem,
                                const Vehicle& vehicle, const std::string& dem_name,
                                const std::string& summary_text) {
  constexpr std::size_t kSide = 1024;
  const GridGeometry& g = map.geometry;
  const std::vector<std::uint8_t> full = traversability_rgb(map, dem);
  // Block means of the cells' colours, as downsample() averages heights.
  const std::size_t factor = downsample_factor(g, kSide);
  const std::size_t w = (g.columns + factor - 1) / factor, h = (g.rows + factor - 1) / factor;
  std::vector<double> sum(3 * w * h, 0.0);
  std::vector<double> count(w * h, 0.0);
  for (std::size_t r = 0; r < g.rows; ++r) {
    for (std::size_t c = 0; c < g.columns; ++c) {
      const std::size_t k = (r / factor) * w + c / factor, i = g.index(c, r);
      for (std::size_t ch = 0; ch < 3; ++ch)
        sum[3 * k + ch] += full[3 * i + ch];
      count[k] += 1.0;
    }
  }
  std::vector<std::uint8_t> small(3 * w * h);
  for (std::size_t k = 0; k < w * h; ++k)
    for (std::size_t ch = 0; ch < 3; ++ch)
      small[3 * k + ch] = static_cast<std::uint8_t>(std::lround(sum[3 * k + ch] / count[k]));
  const std::string png = encode_png_rgb(w, h, small);
  const TraversabilityTotals totals = traversability_totals(map);
  double lo = totals.max_energy_per_metre;
  for (std::size_t i = 0; i < map.verdicts.size(); ++i)
    if (map.verdicts[i] == CellVerdict::go) lo = std::min(lo, map.energy_per_metre[i]);

  std::ostringstream o;
  const std::string title = "terramech terrain traversability: " + vehicle.id;
  o << io::html_page_start(title) << "<h1>" << io::escape_html(title)
    << "</h1>\n<pre class=\"summary\">" << io::escape_html(summary_text) << "</pre>\n";
  o << "<h2>Map</h2>\n<figure>\n<img class=\"map\" width=\"" << w << "\" height=\"" << h
    << "\" alt=\"Traversability of " << io::escape_html(dem_name)
    << "\" src=\"data:image/png;base64," << io::base64(png) << "\">\n<figcaption>"
    << io::escape_html(dem_name) << ": each cell's verdict, or its energy per metre where the "
    << "vehicle can go, over the hillshade; north up; " << format_number(g.width()) << " m x "
    << format_number(g.height()) << " m";
  if (factor > 1)
    o << "; one pixel is the mean colour of " << factor << " x " << factor << " cells";
  o << ".</figcaption>\n</figure>\n";
  // The legend: every verdict with its colour and count.
  const auto cells = static_cast<double>(map.verdicts.size());
  o << "<table class=\"legend\">\n<caption>Legend</caption>\n<tr><th>colour</th><th>verdict"
    << "</th><th>cells</th><th>cells [%]</th></tr>\n";
  const std::pair<CellVerdict, const char*> rows[] = {
      {CellVerdict::go, "go (coloured by its energy per metre, below)"},
      {CellVerdict::too_steep, "too steep"},
      {CellVerdict::rock, "rock taller than the vehicle negotiates"},
      {CellVerdict::soil, "soil without an operating point"},
      {CellVerdict::nodata, "nodata (a hole in the DEM)"}};
  for (const auto& [v, words] : rows) {
    const std::size_t n = map.count(v);
    o << "<tr data-verdict=\"" << verdict_word(v)
      << "\"><td><span class=\"swatch\" style=\"background:" << io::css_colour(verdict_colour(v))
      << "\"></span></td><td>" << words << "</td><td class=\"num\">" << n
      << "</td><td class=\"num\">" << format_number(100.0 * static_cast<double>(n) / cells, 3)
      << "</td></tr>\n";
  }
  o << "</table>\n";
  if (totals.go > 0 && !(totals.max_energy_per_metre > lo)) {
    o << "<h2>Energy per metre of the go cells</h2>\n<p><span class=\"swatch\" style=\"background:"
      << io::css_colour(cost_colour(0.5)) << "\"></span> every go cell: " << format_number(lo)
      << " J/m</p>\n";
  } else if (totals.go > 0) {
    // The colour bar of the cost: the five stops as an SVG gradient, its ends labelled.
    o << "<h2>Energy per metre of the go cells</h2>\n<svg class=\"colourbar\" "
      << "xmlns=\"http://www.w3.org/2000/svg\" width=\"520\" height=\"60\" viewBox=\"0 0 520 60\">"
      << "<defs><linearGradient id=\"cost\">";
    for (int k = 0; k <= 4; ++k) {
      o << "<stop offset=\"" << k * 25 << "%\" stop-color=\""
        << io::css_colour(cost_colour(k / 4.0)) << "\"/>";
    }
    o << "</linearGradient></defs><rect x=\"10\" y=\"5\" width=\"500\" height=\"25\" "
      << "fill=\"url(#cost)\" stroke=\"#444\"/><text x=\"10\" y=\"50\" font-size=\"13\">"
      << format_number(lo) << " J/m</text><text x=\"510\" y=\"50\" font-size=\"13\" "
      << "text-anchor=\"end\">" << format_number(totals.max_energy_per_metre)
      << " J/m</text></svg>\n";
  }
  o << io::html_page_end();
  return o.str();
}

}  // namespace terramech
