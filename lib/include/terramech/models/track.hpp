#pragma once
/// @file track.hpp
/// A track under uniform pressure, docs/models.md section 6.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "terramech/models/bulldozing.hpp"
#include "terramech/models/pressure_sinkage.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/models/thrust.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// One track's contact with the ground.
struct Track {
  double contact_length = 0.0;  ///< l [m]
  double width = 0.0;           ///< b [m]
  Grousers grousers;
};

/// Result of the track model at one load and slip. Forces in [N], lengths in [m].
struct TrackResult {
  double ground_pressure = 0.0;        ///< p = W/(b l) [Pa]
  double sinkage = 0.0;                ///< z [m]
  double contact_length = 0.0;         ///< l [m]
  double compaction_resistance = 0.0;  ///< R_c [N]
  double bulldozing_resistance = 0.0;  ///< R_b, front-face term only [N]
  double soil_thrust = 0.0;            ///< H at the given slip [N]
  double max_soil_thrust = 0.0;        ///< H_max [N]
  double drawbar_pull = 0.0;           ///< H - R_c - R_b [N]
  bool width_exceeds_length = false;   ///< b > l: the plate size in k_c/b is l
  /// z > b' = min(b, l): deeper than the plate size, beyond the plate tests the pressure-sinkage
  /// law is fitted to (the project's validity limit, docs/models.md section 6)
  bool large_sinkage = false;
  [[nodiscard]] bool valid() const { return !large_sinkage; }
};

/// Evaluates one track of contact length `l` and width `b` under the normal load `load` [N] at
/// slip `slip` [-] in [0, 1] (Bekker 1956; Wong 2008 section 2.4):
/// `p = W/(b l)`, `z = (p/(k_c/b' + k_phi))^(1/n)` with `b' = min(b, l)`,
/// `R_c = b (k_c/b' + k_phi) z^(n+1)/(n+1)`, the front-face bulldozing term at a vertical
/// face (`alpha = pi/2`), and Janosi-Hanamoto thrust over the track length.
[[nodiscard]] inline TrackResult evaluate_track(const SoilModel& soil, const Track& track,
                                                double load, double slip) {
  TrackResult r;
  const double b = track.width;
  const double l = track.contact_length;
  const double plate = std::min(b, l);
  r.width_exceeds_length = b > l;
  r.contact_length = l;
  r.ground_pressure = load / (b * l);
  const double k = bekker_modulus(soil.bekker, plate);
  r.sinkage = std::pow(r.ground_pressure / k, 1.0 / soil.bekker.n);
  r.large_sinkage = r.sinkage > plate;
  const double n = soil.bekker.n;
  r.compaction_resistance = b * k * std::pow(r.sinkage, n + 1.0) / (n + 1.0);
  r.bulldozing_resistance = bulldozing_resistance(soil.shear, soil.unit_weight, soil.bulldozing, b,
                                                  r.sinkage, 1.0, 0.0, BulldozingTerms::first_only);
  r.max_soil_thrust = max_soil_thrust(soil.shear, b * l, load, b, track.grousers.height);
  r.soil_thrust =
      r.max_soil_thrust * janosi_hanamoto_factor(slip, l, soil.shear.shear_deformation_modulus);
  r.drawbar_pull = r.soil_thrust - r.compaction_resistance - r.bulldozing_resistance;
  return r;
}

}  // namespace terramech
