#pragma once
/// @file pass_map.hpp
/// The multi-pass map of a traverse (RPAT, seed 000; docs/traverse.md, "Multi-pass"): per DEM
/// cell, how many wheels have run over it and the deepest rut they left. A wheel's pass number
/// is one more than the wheels before it on the cell under its contact point, and the rut it
/// runs in is the deepest those wheels left: it counts itself once per cell, however many steps
/// it stays there, and never takes its own mark for the rut ahead of it. Only the cells wheels
/// touch are stored, so a drive costs nothing per DEM cell.

#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "terramech/terrain/grid.hpp"

namespace terramech {

struct PassMap {
  struct Cell {
    std::uint16_t passes = 0;          ///< wheels that have run over it [-]
    float rut_depth = 0.0f;            ///< the deepest sinkage left in it [m]; NaN: an earlier
                                       ///< traverse's rut of unrecorded depth
    float before_last = 0.0f;          ///< the same before the wheel `last` marked it [m]
    std::uint32_t last = 0xffffffffu;  ///< the wheel that marked it last
  };
  GridGeometry geometry;
  std::shared_ptr<const std::vector<std::uint16_t>> prior;  ///< earlier traverses' passes
  std::unordered_map<std::size_t, Cell> touched;            ///< by cell index
};

/// A map on `geometry` holding the passes of earlier traverses `prior` (one count per cell,
/// row-major; empty for none).
/// @throws InputError when `prior` has the wrong size
[[nodiscard]] PassMap make_pass_map(const GridGeometry& geometry,
                                    std::vector<std::uint16_t> prior = {});

/// The pass number [-] wheel `wheel` would run at with its contact point at (x, y) [m]:
/// 1 + the wheels before it on that cell.
[[nodiscard]] int pass_number(const PassMap& map, double x, double y, std::uint32_t wheel);

/// The rut depth [m] that wheel `wheel` meets at (x, y): the deepest left by the wheels before
/// it (its own marks excluded), or `own_sinkage` [m] for a rut of an earlier traverse, whose
/// depth was not recorded (the same rover's rut is as deep as it sinks).
[[nodiscard]] double pass_rut_depth(const PassMap& map, double x, double y, std::uint32_t wheel,
                                    double own_sinkage);

/// Wheel `wheel` of width `width` [m], heading `yaw` [rad], contact point (x, y) [m], sinking
/// `sinkage` [m], runs over the cells across its width: each counts it once and keeps the
/// deeper rut.
void mark_pass(PassMap& map, double x, double y, double yaw, double width, double sinkage,
               std::uint32_t wheel);

/// Wheel `wheel` came along the segment from (x0, y0) to (x1, y1) [m] before the traverse
/// began, sinking `sinkage` [m] (NaN: unrecorded, as deep as the wheel that meets the rut
/// sinks): the cells across its width along it count it once. The segment is extended back by
/// one cell diagonal, so that a wheel standing at (x0, y0) is in the rut whatever cell edge its
/// contact point falls on.
void mark_approach(PassMap& map, double x0, double y0, double x1, double y1, double width,
                   double sinkage, std::uint32_t wheel);

/// The index of the cell holding (x, y) [m], or none off the map.
[[nodiscard]] std::optional<std::size_t> pass_cell(const GridGeometry& geometry, double x,
                                                   double y);

/// Every cell's passes, earlier traverses included (row-major), for writing the map.
[[nodiscard]] std::vector<std::uint16_t> pass_counts(const PassMap& map);

}  // namespace terramech
