#pragma once
/// @file wheel_placement.hpp
/// Single-wheel placement on a DEM (RPAT eqs. 5-6): a wheel's axle height is the maximum, over
/// its footprint, of the terrain plus the wheel's profile, so the rigid wheel rests on the
/// highest point it touches. The contact angle follows from where that maximum is.

#include "terramech/terrain/grid.hpp"

namespace terramech {

/// The height of the terrain at (x, y) [m], bilinear between cell centres (the border cells
/// extend to the raster's edge). `inside` is set false outside the raster.
/// NaN within a cell of a hole (the bilinear heights need the four cell centres around).
[[nodiscard]] double terrain_height(const HeightGrid& dem, double x, double y, bool& inside);

/// A wheel resting on the terrain.
struct WheelContact {
  double axle_height = 0.0;    ///< [m]
  double contact_angle = 0.0;  ///< from the axle's vertical to the contact point, in the plane
                               ///< of the heading; > 0 ahead (climbing) [rad]
  double cross_angle = 0.0;    ///< the terrain's incline across the wheel, rim to rim at the
                               ///< contact's offset along it; > 0 left side up [rad]
  double contact_x = 0.0;      ///< [m]
  double contact_y = 0.0;      ///< [m]
  /// The point of the wheel's centre line at the contact's offset along it [m]: where the
  /// wheel runs in a rut and leaves one (the contact itself may lie on a rim).
  double rut_x = 0.0, rut_y = 0.0;
  bool on_map = true;   ///< the whole footprint lies on the raster
  bool on_data = true;  ///< every height of the footprint is known (no hole in the DEM under it);
                        ///< when false the other fields are not meaningful
};

/// Places a wheel of radius `radius` and width `width` [m] centred (in plan) at (x, y) [m],
/// rolling along `heading` [rad, counter-clockwise from +x]: the terrain is sampled on 13
/// points along the wheel and on three lines across it (both rims and the middle), the axle
/// height is `max(z(u) + sqrt(r^2 - u^2))`, refined along the best sample's line by Brent's
/// method between its neighbours (to about a micrometre), `contact_angle = asin(u / r)`, and
/// `cross_angle` from the terrain at both rims at that offset. On a uniform slope of
/// inclination theta along the heading the contact angle is theta.
/// `dem_has_holes`: whether any cell of `dem` is nodata; only then is every cell under the
/// wheel checked for one (a drive tells it once for its DEM; the default checks).
[[nodiscard]] WheelContact place_wheel(const HeightGrid& dem, double x, double y, double heading,
                                       double radius, double width, bool dem_has_holes = true);

}  // namespace terramech
