#include "terramech/terrain/craters.hpp"

#include <algorithm>
#include <cmath>

#include "io/spec_parameters.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/numerics/random.hpp"

namespace terramech {
namespace {

constexpr std::string_view kAllowedCraters = "allowed: none, moon, sfd:c=0.0794,b=2";
constexpr double kEjectaReach = 2.0;  // the ejecta blanket ends at 2 R

// Pike's fits are in kilometres: X_km = a D_km^1.01.
double pike(double a, double diameter) {
  return 1000.0 * a * std::pow(diameter / 1000.0, 1.01);
}

}  // namespace

CraterLaw lunar_crater_law() {
  return {std::pow(10.0, -1.1), 2.0, "moon"};
}

CraterLaw parse_crater_law(std::string_view spec) {
  if (spec == "moon") return lunar_crater_law();
  const std::size_t colon = spec.find(':');
  if (spec.substr(0, colon) != "sfd" || colon == std::string_view::npos) {
    throw InputError("CraterLaw spec: unknown crater law \"" + std::string(spec) + "\" (" +
                     std::string(kAllowedCraters) + ")");
  }
  const auto p = detail::spec_parameters(spec.substr(colon + 1), {"c", "b"}, spec, "CraterLaw spec",
                                         kAllowedCraters);
  const double c = p.at("c");
  const double b = p.at("b");
  if (!(c > 0.0) || !(b > 0.0) || b > 10.0) {
    throw InputError("CraterLaw spec: c must be positive and b in (0, 10], got \"" +
                     std::string(spec) + "\"");
  }
  return {c, b, std::string(spec)};
}

double craters_between(const CraterLaw& law, double d_min, double d_max) {
  return law.c * (std::pow(d_min, -law.b) - std::pow(d_max, -law.b));
}

double crater_depth(double diameter) {
  return pike(0.196, diameter);
}

double crater_rim_height(double diameter) {
  return pike(0.036, diameter);
}

namespace {

// The profile with depth and rim already known; r2 the squared distance.
double profile(double radius, double depth, double rim, double r2) {
  const double r2_rim = radius * radius;
  if (r2 <= r2_rim) return rim - depth + depth * r2 / r2_rim;
  const double reach = kEjectaReach * radius;
  if (r2 >= reach * reach) return 0.0;
  const double end = 1.0 / (kEjectaReach * kEjectaReach * kEjectaReach);
  const double u = r2_rim / r2;  // (R/r)^2
  return rim * (u * std::sqrt(u) - end) / (1.0 - end);
}

}  // namespace

double crater_profile(double diameter, double r) {
  return profile(0.5 * diameter, crater_depth(diameter), crater_rim_height(diameter), r * r);
}

std::vector<Crater> draw_craters(const CraterLaw& law, double d_min, double d_max,
                                 const GridGeometry& site, std::uint64_t seed) {
  if (!(d_min > 0.0) || !(d_max > d_min) || !std::isfinite(d_max)) {
    throw InputError("crater diameters must satisfy 0 < minimum < maximum, got " +
                     format_number(d_min) + " m and " + format_number(d_max) + " m");
  }
  const double area = site.width() * site.height();
  const double mean = area * craters_between(law, d_min, d_max);
  constexpr double kMaxCraters = 1e7;
  if (!(mean <= kMaxCraters)) {
    throw InputError("the crater law asks for " + format_number(mean) +
                     " craters on this site; at most 1e7 (raise SiteOptions::crater_min)");
  }
  TerrainRandom random(seed, TerrainStream::craters);
  const std::uint64_t n = random.poisson(mean);
  const double lo = std::pow(d_min, -law.b);
  const double hi = std::pow(d_max, -law.b);
  std::vector<Crater> craters;
  craters.reserve(n);
  for (std::uint64_t k = 0; k < n; ++k) {
    Crater c;
    c.x = random.uniform(site.x_min, site.x_min + site.width());
    c.y = random.uniform(site.y_min(), site.y_max);
    // Inversion of the truncated law: N(>=D) - N(>=d_max) is uniform.
    c.diameter = std::pow(lo - random.uniform() * (lo - hi), -1.0 / law.b);
    c.depth = crater_depth(c.diameter);
    c.rim_height = crater_rim_height(c.diameter);
    craters.push_back(c);
  }
  return craters;
}

void apply_craters(HeightGrid& grid, const std::vector<Crater>& craters) {
  const GridGeometry& g = grid.geometry;
  for (const Crater& k : craters) {
    const double radius = 0.5 * k.diameter;
    const double r2_rim = radius * radius;
    // The pre-impact level: the mean height over the bowl.
    double sum = 0.0;
    std::size_t inside = 0;
    for_each_cell_within(g, k.x, k.y, radius, [&](std::size_t c, std::size_t r, double, double) {
      sum += grid.at(c, r);
      ++inside;
    });
    if (inside == 0) continue;  // smaller than a cell: nothing of it is on the raster
    const double level = sum / static_cast<double>(inside);
    for_each_cell_within(g, k.x, k.y, kEjectaReach * radius,
                         [&](std::size_t c, std::size_t r, double dx, double dy) {
                           const double r2 = dx * dx + dy * dy;
                           double& z = grid.at(c, r);
                           const double p = profile(radius, k.depth, k.rim_height, r2);
                           z = r2 <= r2_rim ? level + p + (r2 / r2_rim) * (z - level) : z + p;
                         });
  }
}

}  // namespace terramech
