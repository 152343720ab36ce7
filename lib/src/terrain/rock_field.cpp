#include "terramech/terrain/rock_field.hpp"

#include <algorithm>
#include <cmath>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/numerics/random.hpp"

namespace terramech {
namespace {

// Inverse of a power table's cumulative number: the D with N(D) = n.
double power_table_inverse(const RockDistribution& law, double n) {
  const auto& t = law.table;
  std::size_t i = 0;
  while (i + 2 < t.size() && n <= t[i + 1].second)
    ++i;
  const double b = std::log(t[i].second / t[i + 1].second) / std::log(t[i + 1].first / t[i].first);
  return t[i].first * std::pow(n / t[i].second, -1.0 / b);
}

double draw_diameter(const RockDistribution& law, double d_min, double d_max,
                     TerrainRandom& random) {
  if (law.law == RockDistribution::Law::power_table) {
    const double hi = cumulative_number(law, d_min);
    const double lo = cumulative_number(law, d_max);
    return std::min(power_table_inverse(law, hi - random.uniform() * (hi - lo)), d_max);
  }
  const double q = law.exponent;
  for (;;) {
    const double d = d_min - std::log(1.0 - random.uniform()) / q;
    if (d >= d_max) continue;
    if (law.law == RockDistribution::Law::number) return d;
    if (random.uniform() <= (d_min / d) * (d_min / d)) return d;
  }
}

}  // namespace

const RockDistribution& rock_field_law(const RockSite& site) {
  if (site.number_law) return *site.number_law;
  if (site.area_law) return *site.area_law;
  throw InputError("rocks \"" + site.name + "\" have no size law");
}

double rocks_between(const RockSite& site, double d_min, double d_max) {
  const RockDistribution& law = rock_field_law(site);
  return cumulative_number(law, d_min) - cumulative_number(law, d_max);
}

std::vector<Rock> draw_rocks(const RockSite& site, double d_min, double d_max,
                             const GridGeometry& g, std::uint64_t seed) {
  if (!(d_min > 0.0) || !(d_max > d_min) || !std::isfinite(d_max)) {
    throw InputError("rock diameters must satisfy 0 < minimum < maximum, got " +
                     format_number(d_min) + " m and " + format_number(d_max) + " m");
  }
  const RockDistribution& law = rock_field_law(site);
  const double mean = g.width() * g.height() * rocks_between(site, d_min, d_max);
  if (!(mean <= 1e7)) {
    throw InputError("the rock law asks for " + format_number(mean) +
                     " rocks on this site; at most 1e7 (raise SiteOptions::rock_min)");
  }
  TerrainRandom random(seed, TerrainStream::rocks);
  const std::uint64_t n = random.poisson(mean);
  std::vector<Rock> rocks;
  rocks.reserve(n);
  for (std::uint64_t k = 0; k < n; ++k) {
    Rock r;
    r.x = random.uniform(g.x_min, g.x_min + g.width());
    r.y = random.uniform(g.y_min(), g.y_max);
    r.diameter = draw_diameter(law, d_min, d_max, random);
    r.height = site.heights.slope * r.diameter + site.heights.offset;
    rocks.push_back(r);
  }
  return rocks;
}

void apply_rocks(HeightGrid& grid, const std::vector<Rock>& rocks) {
  const GridGeometry& g = grid.geometry;
  std::vector<float> layer(g.cells(), 0.0F);
  for (const Rock& k : rocks) {
    const double radius = 0.5 * k.diameter;
    for_each_cell_within(
        g, k.x, k.y, radius, [&](std::size_t c, std::size_t r, double dx, double dy) {
          const double u = 1.0 - (dx * dx + dy * dy) / (radius * radius);
          float& h = layer[g.index(c, r)];
          h = std::max(h, static_cast<float>(k.height * std::sqrt(std::max(0.0, u))));
        });
  }
  for (std::size_t i = 0; i < layer.size(); ++i)
    grid.heights[i] += static_cast<double>(layer[i]);
}

}  // namespace terramech
