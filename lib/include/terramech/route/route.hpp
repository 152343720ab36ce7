#pragma once
/// @file route.hpp
/// Routes over a DEM (docs/routes.md): an A* search on the DEM's grid with 16-connected moves,
/// each move costed by the directional cost table of the soil under it along its own heading,
/// integrated over the cells it crosses.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "terramech/numerics/large_allocator.hpp"
#include "terramech/route/cost_table.hpp"
#include "terramech/terrain/grid.hpp"
#include "terramech/terrain/rock_field.hpp"

namespace terramech {

/// One cell of a route map: what the search reads for every piece of a move that crosses it,
/// together in 12 bytes (one cache line holds five cells; the search is bound by memory).
struct RouteCell {
  float gradient_x = 0.0F;  ///< dz/dx by central differences [-]
  float gradient_y = 0.0F;  ///< dz/dy (y north) [-]
  std::uint16_t soil = 0;   ///< index into RouteMap::tables
  NoGo verdict = NoGo::go;  ///< go, rock, nodata or soil
};

/// What the planner searches: per cell the height gradient, the soil and the cell's own no-go
/// (rock, nodata, soil); the soils' cost tables.
struct RouteMap {
  GridGeometry geometry;
  /// Row-major, as the DEM's (in huge pages where the system has them).
  std::vector<RouteCell, detail::LargeAllocator<RouteCell>> cells;
  std::vector<CostTable> tables;   ///< by soil-map index
  std::size_t rocks_too_tall = 0;  ///< rocks above the negotiable height
};

/// The route map of `dem` with the soils of `soil_map` (tables[k] for soil_map.soils[k]):
/// cells without a finite height (holes), and those within `rock_margin` and one cell of one,
/// are nodata; cells within `rock_margin` [m] (the vehicle's
/// half-width) of a rock's disc taller than `max_rock_height` [m] are rock; cells whose soil has
/// no operating point are soil. Cells within `edge_margin` [m] (the wheels' reach from the
/// body reference at any heading; empty: `rock_margin`) and one cell of the map's edge are
/// nodata too.
/// @throws InputError when the maps differ in geometry or the tables in number
[[nodiscard]] RouteMap route_map(const HeightGrid& dem, const SoilMap& soil_map,
                                 std::vector<CostTable> tables, const std::vector<Rock>& rocks,
                                 std::optional<double> max_rock_height, double rock_margin,
                                 std::optional<double> edge_margin = std::nullopt);

/// How to search.
struct RouteOptions {
  RouteCost cost = RouteCost::energy;
  int connectivity = 16;  ///< 8, 16 or 32 moves per cell
  /// Arrive at the goal along a move whose heading [rad, counter-clockwise from +x] is within
  /// arrival_tolerance() of this one; empty: any heading.
  std::optional<double> heading_at_goal;
  /// A start, via or goal in a no-go cell moves to the nearest go cell whose centre is within
  /// this distance [m] (the lowest cell index among equally near ones); 0: never.
  double snap = 0.0;
};

/// How close to a requested arrival heading the last move comes at most [rad]: half the widest
/// gap between neighbouring move headings (13.3 deg for 16 moves on square cells, 22.5 deg for 8).
[[nodiscard]] double arrival_tolerance(const GridGeometry& geometry, int connectivity);

/// One vertex of a route: a cell centre, with the move that arrives there (the first vertex
/// with the first move).
struct RoutePoint {
  double x = 0.0, y = 0.0;  ///< map coordinates [m]
  double z = 0.0;           ///< the DEM's height [m]
  double heading = 0.0;     ///< counter-clockwise from +x [rad]
  double pitch = 0.0;       ///< along the move, positive uphill [rad]
  double roll = 0.0;        ///< positive left side up [rad]
  std::size_t soil = 0;     ///< index into RouteMap::tables
  double cost = 0.0;        ///< cost so far [J, s or m]
};

/// Whether a route was found.
enum class RouteStatus : std::uint8_t { found, no_route };

/// A route, or why there is none.
struct RouteResult {
  RouteStatus status = RouteStatus::no_route;
  RouteCost cost = RouteCost::energy;            ///< what was minimised
  std::string reason;                            ///< why no route: one line
  std::optional<std::array<double, 2>> nearest;  ///< no route: the reachable cell nearest the goal
  /// No route: what blocked it. The start's, a via's or the goal's own no-go cell; else the
  /// commonest reason of the no-go moves out of the region the search reached; `go` when the
  /// goal was reachable but not along the heading asked; empty when a route was found.
  std::optional<NoGo> blocked_by;
  std::vector<RoutePoint> path;
  double total_cost = 0.0;                ///< [J, s or m]
  double length = 0.0;                    ///< along the ground [m]
  double energy = 0.0;                    ///< [J]
  double time = 0.0;                      ///< at the vehicle's speed [s]
  double max_pitch = 0.0;                 ///< largest |pitch| over the cells crossed [rad]
  double max_roll = 0.0;                  ///< largest |roll| over the cells crossed [rad]
  std::optional<double> heading_at_goal;  ///< the arrival heading asked for [rad]
  double heading_tolerance = 0.0;         ///< arrival_tolerance() when one was asked [rad]
  /// The points moved out of no-go cells (RouteOptions::snap): which ("the start", "a via",
  /// "the goal") and where to (the cell's centre [m]).
  std::vector<std::pair<std::string, std::array<double, 2>>> moved;
  std::size_t expanded = 0;  ///< cells expanded
  double wall_time = 0.0;    ///< [s]
};

/// The least-cost route through `points` (from, vias, to: map coordinates [m]) on `map`, whose
/// heights are `dem`'s.
/// @throws InputError for a point outside the map, fewer than two points or a bad connectivity
[[nodiscard]] RouteResult plan_route(const HeightGrid& dem, const RouteMap& map,
                                     const std::vector<std::array<double, 2>>& points,
                                     const RouteOptions& options);

}  // namespace terramech
