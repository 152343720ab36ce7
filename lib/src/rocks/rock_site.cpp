#include "terramech/rocks/rock_site.hpp"

#include <cmath>

#include "io/spec_parameters.hpp"
#include "terramech/error.hpp"

namespace terramech {
namespace {

constexpr std::string_view kAllowedRocks =
    "allowed: vl1, vl2, lunar, golombek:k=0.1, number:L=6.84,s=8.30, area:K=0.176,q=2.73";

// The seed's Fig. 5 diameters [m].
const double kTableDiameters[] = {1,    0.8, 0.6,  0.55, 0.5,   0.4,  0.325, 0.3,  0.25,
                                  0.22, 0.2, 0.13, 0.1,  0.075, 0.05, 0.03,  0.015};

}  // namespace

RockSite parse_rock_site(std::string_view spec) {
  RockSite site;
  site.name = std::string(spec);
  if (spec == "vl1" || spec == "vl2") {
    const int lander = spec == "vl1" ? 1 : 2;
    site.number_law = viking_number_law(lander);
    site.area_law = viking_area_law(lander);
    site.heights = viking_height_law(lander);
    return site;
  }
  if (spec == "lunar") {
    site.number_law = lunar_rock_law();
    site.heights = viking_height_law(2);
    return site;
  }
  const std::size_t colon = spec.find(':');
  const std::string_view kind = spec.substr(0, colon);
  const std::string_view rest = colon == std::string_view::npos ? "" : spec.substr(colon + 1);
  site.heights = viking_height_law(2);
  if (kind == "golombek") {
    site.area_law = golombek_law(
        detail::spec_parameters(rest, {"k"}, spec, "RockSite spec", kAllowedRocks).at("k"));
  } else if (kind == "number" || kind == "area") {
    const bool number = kind == "number";
    const std::string_view ck = number ? "L" : "K";
    const std::string_view ek = number ? "s" : "q";
    const auto p = detail::spec_parameters(rest, {ck, ek}, spec, "RockSite spec", kAllowedRocks);
    const double c = p.find(ck)->second;
    const double e = p.find(ek)->second;
    if (!(c > 0.0) || !(e > 0.0) || (!number && !(c < 1.0))) {
      throw InputError(
          "RockSite spec: " +
          std::string(number ? "L and s must be positive" : "K must be in (0, 1) and q positive") +
          ", got \"" + std::string(spec) + "\"");
    }
    RockDistribution law{number ? RockDistribution::Law::number : RockDistribution::Law::area,
                         c,
                         e,
                         std::string(spec),
                         {}};
    (number ? site.number_law : site.area_law) = law;
  } else {
    throw InputError("RockSite spec: unknown rock distribution \"" + std::string(spec) + "\" (" +
                     std::string(kAllowedRocks) + ")");
  }
  return site;
}

const RockDistribution& law_for(const RockSite& site, MfpMode mode) {
  if (mode == MfpMode::seed) {
    if (!site.area_law) {
      throw InputError("MfpMode::seed uses the area law's K and q; rocks \"" + site.name +
                       "\" has no area law");
    }
    return *site.area_law;
  }
  return site.number_law ? *site.number_law : *site.area_law;
}

double rocks_in_area(const RockSite& site, double d, double area) {
  const RockDistribution& law = site.number_law ? *site.number_law : *site.area_law;
  return std::floor(area * cumulative_number(law, d));
}

ScaleSweep mfp_scale_sweep(const RockSite& site, MfpMode mode, double diagonal, double length,
                           double max_rock_height) {
  const RockDistribution& law = law_for(site, mode);
  auto at = [&](double scale) {
    ScalePoint p;
    p.scale = scale;
    p.diagonal = scale * diagonal;
    p.min_diameter = limiting_diameter(site.heights, scale * max_rock_height);
    if (p.min_diameter > 0.0 || law.law == RockDistribution::Law::number || mode == MfpMode::seed) {
      p.mean_free_path = mean_free_path(law, mode, p.diagonal, p.min_diameter).mean_free_path;
    }
    p.in_lengths = p.mean_free_path / (scale * length);
    return p;
  };
  ScaleSweep sweep;
  constexpr int kPoints = 61;
  for (int k = 0; k < kPoints; ++k)
    sweep.points.push_back(at(std::pow(10.0, -1.0 + 2.0 * k / (kPoints - 1))));
  std::size_t best = 0;
  for (std::size_t k = 1; k < sweep.points.size(); ++k) {
    if (sweep.points[k].in_lengths > sweep.points[best].in_lengths) best = k;
  }
  if (best == 0 || best + 1 == sweep.points.size()) return sweep;
  // Golden-section search for the maximum on log(scale) between the neighbours.
  double a = std::log(sweep.points[best - 1].scale);
  double b = std::log(sweep.points[best + 1].scale);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - g * (b - a);
  double d = a + g * (b - a);
  for (int it = 0; it < 80; ++it) {
    if (at(std::exp(c)).in_lengths > at(std::exp(d)).in_lengths) {
      b = d;
    } else {
      a = c;
    }
    c = b - g * (b - a);
    d = a + g * (b - a);
  }
  sweep.best = at(std::exp(0.5 * (a + b)));
  return sweep;
}

std::vector<MfpTableRow> mfp_table(const RockSite& site, MfpMode mode, double diagonal,
                                   double area) {
  const RockDistribution& law = law_for(site, mode);
  std::vector<MfpTableRow> rows;
  for (const double d : kTableDiameters) {
    rows.push_back({.min_diameter = d,
                    .number_of_rocks = rocks_in_area(site, d, area),
                    .rock_height = site.heights.slope * d + site.heights.offset,
                    .mean_free_path = mean_free_path(law, mode, diagonal, d).mean_free_path});
  }
  return rows;
}

}  // namespace terramech
