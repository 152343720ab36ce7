#pragma once
/// @file traversability.hpp
/// Where on a DEM a vehicle can go, and what each metre costs (docs/terrain.md,
/// "Traversability"): per cell the steepest slope over the vehicle's wheelbase against the
/// vehicle's maximum climbable slope on the cell's soil (max_climbable_slope: the verdict of
/// the report), and listed rocks taller than the vehicle negotiates; the cost is the energy per
/// metre of the operating point on that slope and soil, driving straight up the steepest
/// direction (the worst heading).

#include <cstdint>
#include <string>
#include <vector>

#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil.hpp"
#include "terramech/terrain/grid.hpp"
#include "terramech/terrain/rock_field.hpp"
#include "terramech/vehicle/vehicle.hpp"

namespace terramech {

/// Why a cell is no-go.
enum class CellVerdict : std::uint8_t {
  go = 0,
  too_steep = 1,  ///< slope above the vehicle's maximum on the cell's soil
  rock = 2,       ///< covered by a rock taller than the vehicle negotiates
  soil = 3,       ///< the vehicle has no operating point on this soil even on level ground
  nodata = 4,     ///< no height at the cell or within the slope baseline around it (a hole)
};

struct TraversabilityOptions {
  PerformanceOptions performance;  ///< model, slip limit, speed, efficiency (slope is ignored)
  double baseline = 0.0;  ///< slope baseline [m]; 0: the wheelbase, else the vehicle length,
                          ///< else the DEM default (1 m or two cells)
  double friction = 0.7;  ///< wheel-rock friction for the negotiable rock height [-]
  int cost_slopes = 33;   ///< slopes tabulated from 0 to the maximum for the cost
};

/// What the vehicle can do on one soil of the map.
struct SoilLimits {
  std::string soil;
  double max_slope = 0.0;  ///< [rad]
  bool level_ok = false;
  std::vector<double> slopes;            ///< [rad], 0 to max_slope
  std::vector<double> energy_per_metre;  ///< at each slope [J/m]
};

struct TraversabilityMap {
  GridGeometry geometry;
  std::vector<CellVerdict> verdicts;      ///< per cell
  std::vector<double> energy_per_metre;   ///< per cell [J/m]; 0 where no-go
  std::vector<SoilLimits> soils;          ///< by soil-map index
  double baseline = 0.0;                  ///< [m]
  std::optional<double> max_rock_height;  ///< [m]; empty without rock geometry
  std::size_t rocks_too_tall = 0;
  /// Number of cells per verdict, indexed by CellVerdict.
  [[nodiscard]] std::size_t count(CellVerdict v) const;
};

/// The energy per metre [J/m] at `slope` [rad] from a soil's table, linear between slopes.
[[nodiscard]] double energy_at(const SoilLimits& limits, double slope);

/// The traversability map of `vehicle` on `dem` with the soils of `soil_map`, `soils[k]`
/// being soil_map.soils[k] loaded; `rocks` may be empty.
/// @throws InputError when the maps differ in geometry, a soil is missing, or the options are
///   invalid
[[nodiscard]] TraversabilityMap traversability_map(const HeightGrid& dem, const SoilMap& soil_map,
                                                   const std::vector<Soil>& soils,
                                                   const Vehicle& vehicle,
                                                   const std::vector<Rock>& rocks,
                                                   const TraversabilityOptions& options);

}  // namespace terramech
