#pragma once
/// @file grid.hpp
/// Rasters on a regular grid: a digital elevation model (heights in metres) and a soil map
/// (one soil per cell). Row 0 is the northern (top) row, as in GeoTIFF; column 0 the western.
/// Coordinates are those of the file's georeferencing, in metres; a generated site has its
/// lower-left corner at (0, 0).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "terramech/error.hpp"

namespace terramech {

/// The most cells a raster may have (8192 x 8192): read, generated or written.
inline constexpr std::size_t kMaxGridCells = std::size_t{1} << 26;

/// The coordinate reference system of a raster's coordinates, as its file gave it (GDAL's OSR);
/// empty for a raster without one (a generated site, a PGM). Outputs on the same grid carry it.
struct CoordinateSystem {
  std::string wkt;   ///< the CRS as WKT (GDAL's export), "" for none
  std::string name;  ///< its name ("WGS 84 / UTM zone 33N"), "" when it has none
  std::string code;  ///< its authority code ("EPSG:32633"), "" when it has none

  [[nodiscard]] bool empty() const { return wkt.empty(); }
};

/// Where the cells of a raster are. Cells are `cell_x` by `cell_y` metres; (x_min, y_max) is
/// the outer corner of cell (0, 0).
struct GridGeometry {
  std::size_t columns = 0;
  std::size_t rows = 0;
  double cell_x = 1.0;   ///< cell width [m], > 0
  double cell_y = 1.0;   ///< cell height [m], > 0
  double x_min = 0.0;    ///< western edge [m]
  double y_max = 0.0;    ///< northern edge [m]
  CoordinateSystem crs;  ///< of the coordinates; empty when the raster has none

  /// Number of cells.
  [[nodiscard]] std::size_t cells() const { return columns * rows; }
  /// Width and height of the raster [m].
  [[nodiscard]] double width() const { return static_cast<double>(columns) * cell_x; }
  [[nodiscard]] double height() const { return static_cast<double>(rows) * cell_y; }
  /// Southern edge [m].
  [[nodiscard]] double y_min() const { return y_max - height(); }
  /// x of the centre of column `column` [m].
  [[nodiscard]] double x(std::size_t column) const {
    return x_min + (static_cast<double>(column) + 0.5) * cell_x;
  }
  /// y of the centre of row `row` [m].
  [[nodiscard]] double y(std::size_t row) const {
    return y_max - (static_cast<double>(row) + 0.5) * cell_y;
  }
  /// Index of cell (column, row) in row-major storage.
  [[nodiscard]] std::size_t index(std::size_t column, std::size_t row) const {
    return row * columns + column;
  }
};

/// True when `a` and `b` have the same cells: counts equal, sizes and corner equal to 1e-9
/// relative (a soil map and its DEM must). The CRS is not compared: a soil map drawn without
/// one lies on its DEM's cells.
[[nodiscard]] inline bool same_geometry(const GridGeometry& a, const GridGeometry& b) {
  const auto close = [](double x, double y) {
    return std::abs(x - y) <= 1e-9 * std::max(1.0, std::abs(x));
  };
  return a.columns == b.columns && a.rows == b.rows && close(a.cell_x, b.cell_x) &&
         close(a.cell_y, b.cell_y) && close(a.x_min, b.x_min) && close(a.y_max, b.y_max);
}

/// Calls `f(column, row, dx, dy)` for every cell of `g` whose centre lies within `radius` [m]
/// of (x, y), with (dx, dy) the centre's offset from that point [m].
template <class F>
void for_each_cell_within(const GridGeometry& g, double x, double y, double radius, F&& f) {
  const auto first = [](double v, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(std::ceil(v - 0.5), 0.0, static_cast<double>(n)));
  };
  const auto end = [](double v, std::size_t n) {
    return static_cast<std::size_t>(
        std::clamp(std::floor(v - 0.5) + 1.0, 0.0, static_cast<double>(n)));
  };
  const std::size_t c0 = first((x - radius - g.x_min) / g.cell_x, g.columns);
  const std::size_t c1 = end((x + radius - g.x_min) / g.cell_x, g.columns);
  const std::size_t r0 = first((g.y_max - y - radius) / g.cell_y, g.rows);
  const std::size_t r1 = end((g.y_max - y + radius) / g.cell_y, g.rows);
  const double r2 = radius * radius;
  for (std::size_t r = r0; r < r1; ++r) {
    const double dy = g.y(r) - y;
    for (std::size_t c = c0; c < c1; ++c) {
      const double dx = g.x(c) - x;
      if (dx * dx + dy * dy <= r2) f(c, r, dx, dy);
    }
  }
}

/// A digital elevation model: one height per cell [m], row-major. A cell the DEM has no height
/// for (its file's nodata value, or NaN) holds a quiet NaN: a hole, which every user of the grid
/// treats as such (no slope, no-go, a traverse stops before it; docs/terrain.md, "Nodata").
/// Every other height is finite.
struct HeightGrid {
  GridGeometry geometry;
  std::vector<double> heights;

  /// True when cell (column, row) has a height.
  [[nodiscard]] bool has(std::size_t column, std::size_t row) const {
    return !std::isnan(heights[geometry.index(column, row)]);
  }
  /// The number of cells without a height.
  [[nodiscard]] std::size_t nodata_count() const {
    return static_cast<std::size_t>(
        std::count_if(heights.begin(), heights.end(), [](double z) { return std::isnan(z); }));
  }

  [[nodiscard]] double at(std::size_t column, std::size_t row) const {
    return heights[geometry.index(column, row)];
  }
  [[nodiscard]] double& at(std::size_t column, std::size_t row) {
    return heights[geometry.index(column, row)];
  }
};

/// A soil map: per cell an index into `soils`, the soil-database ids of the map.
struct SoilMap {
  GridGeometry geometry;
  std::vector<std::uint16_t> cells;  ///< row-major indices into `soils`
  std::vector<std::string> soils;    ///< soil ids ("marssim-sand"), index = raster value
};

/// Checks that `soil_map` lies on the cells of the DEM `dem` (same_geometry) and names as many
/// soils as `loaded`, the soils (or the cost tables of the soils) a user of the map prepared.
/// @throws InputError naming both grids' sizes, or both counts
inline void check_soil_map(const GridGeometry& dem, const SoilMap& soil_map, std::size_t loaded) {
  if (!same_geometry(dem, soil_map.geometry)) {
    throw InputError("the soil map's grid (" + std::to_string(soil_map.geometry.columns) + " x " +
                     std::to_string(soil_map.geometry.rows) + " cells) differs from the DEM's (" +
                     std::to_string(dem.columns) + " x " + std::to_string(dem.rows) +
                     "); they must have the same cells");
  }
  if (loaded != soil_map.soils.size()) {
    throw InputError("the soil map names " + std::to_string(soil_map.soils.size()) + " soils; " +
                     std::to_string(loaded) + " were loaded");
  }
}

}  // namespace terramech
