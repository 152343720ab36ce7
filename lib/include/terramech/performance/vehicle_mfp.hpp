#pragma once
/// @file vehicle_mfp.hpp
/// A vehicle's mean free path at a rock site: the site's rock statistics (rocks/) met with the
/// vehicle's negotiable rock height and diagonal (terrainability.hpp).

#include <optional>

#include "terramech/rocks/rock_site.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// The mean free path of a vehicle at a site, when its file has the geometry for it.
struct VehicleMfp {
  double diagonal = 0.0;         ///< [m]
  double length = 0.0;           ///< vehicle length [m]
  double max_rock_height = 0.0;  ///< [m]
  double min_diameter = 0.0;     ///< D0 [m]
  MeanFreePath mfp;
  double in_lengths = 0.0;  ///< mean free path / length [-]
};
/// Empty when the vehicle has no length and width, or no negotiable rock height.
[[nodiscard]] std::optional<VehicleMfp> vehicle_mean_free_path(const Vehicle& v,
                                                               const RockSite& site, MfpMode mode,
                                                               double mu = 0.7);

}  // namespace terramech
