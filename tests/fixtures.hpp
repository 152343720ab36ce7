#pragma once
// Soils and vehicles the model tests share, in SI, with their sources.

#include <numbers>

#include "terramech/soil/soil.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace test_fixtures {

/// Wong, Theory of Ground Vehicles, 4th ed. (2008), Table 2.3: dry sand (Land Locomotion
/// Laboratory), n = 1.1, k_c = 0.99 kN/m^(n+1), k_phi = 1528.43 kN/m^(n+2), c = 1.04 kPa,
/// phi = 28 deg; K = 1 cm and the density 1600 kg/m^3 are assumed (as in soils/dry-sand-lll).
inline terramech::Soil dry_sand() {
  terramech::Soil s;
  s.id = "sand";
  s.density = 1600.0;
  s.bekker = {1.1, 990.0, 1528430.0, {}};
  s.shear = {1040.0, 28.0 * std::numbers::pi / 180.0, 0.01};
  return s;
}

/// The lunar soil of the NASA LTV white paper (Li and Bingham 2022, NTRS 20220010732) and of
/// Akin's LRV example: n = 1, k_c = 1400 N/m^2, k_phi = 820000 N/m^3, c = 170 Pa,
/// phi = 0.576 rad (33 deg), K = 0.0178 m, gamma = 2472 N/m^3 under lunar gravity.
inline terramech::Soil lunar_soil() {
  terramech::Soil s;
  s.id = "lunar";
  s.density = 2472.0 / 1.62;
  s.bekker = {1.0, 1400.0, 820000.0, {}};
  s.shear = {170.0, 0.576, 0.0178};
  return s;
}

/// Akin's LRV case: four 0.813 m x 0.229 m wheels, 259 N on each, on the Moon.
inline terramech::Vehicle akin_lrv() {
  terramech::Vehicle v;
  v.id = "lrv";
  v.gravity = terramech::gravity::moon;
  v.mass = 4 * 259.0 / terramech::gravity::moon;
  v.wheels = terramech::WheelSet{4, 0.813, 0.229, 4, {}, 2, {}};
  return v;
}

}  // namespace test_fixtures
