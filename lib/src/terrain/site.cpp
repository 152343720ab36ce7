#include "terramech/terrain/site.hpp"

#include <algorithm>

#include "terramech/io/format.hpp"

namespace terramech {

Site generate_site(const SiteOptions& o) {
  Site site;
  site.dem = generate_fbm(o.fbm);
  const GridGeometry& g = site.dem.geometry;
  const double area = g.width() * g.height();
  const double cell = std::max(g.cell_x, g.cell_y);
  if (o.craters) {
    site.craters = draw_craters(*o.craters, o.crater_min, o.crater_max, g, o.fbm.seed);
    apply_craters(site.dem, site.craters);
    site.crater_provenance = {o.crater_spec, area, o.crater_min, o.crater_max};
    if (o.crater_min < 4.0 * cell) {
      site.warnings.push_back("craters smaller than 4 cells (" + format_number(4.0 * cell) +
                              " m) are poorly resolved on the raster");
    }
  }
  if (o.rocks) {
    site.rocks = draw_rocks(*o.rocks, o.rock_min, o.rock_max, g, o.fbm.seed);
    apply_rocks(site.dem, site.rocks);
    site.rock_provenance = {o.rocks->name, area, o.rock_min, o.rock_max};
    if (o.rock_min < 2.0 * cell) {
      site.warnings.push_back("rocks smaller than 2 cells (" + format_number(2.0 * cell) +
                              " m) are poorly resolved on the raster; the rock list has them all");
    }
  }
  if (o.soil_rules) {
    site.soil_map =
        apply_soil_rules(*o.soil_rules, site.dem, site.craters, o.fbm.seed, &site.warnings);
  }
  return site;
}

}  // namespace terramech
