#include "terramech/performance/vehicle_mfp.hpp"

#include "terramech/performance/terrainability.hpp"

namespace terramech {

std::optional<VehicleMfp> vehicle_mean_free_path(const Vehicle& v, const RockSite& site,
                                                 MfpMode mode, double mu) {
  const auto diagonal = vehicle_diagonal(v);
  const auto height = max_negotiable_rock_height(v, mu);
  if (!diagonal || !height) return std::nullopt;
  VehicleMfp m;
  m.diagonal = *diagonal;
  m.length = *v.geometry.length;
  m.max_rock_height = *height;
  m.min_diameter = limiting_diameter(site.heights, *height);
  m.mfp = mean_free_path(law_for(site, mode), mode, m.diagonal, m.min_diameter);
  m.in_lengths = m.mfp.mean_free_path / m.length;
  return m;
}

}  // namespace terramech
