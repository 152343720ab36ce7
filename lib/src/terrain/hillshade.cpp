#include "terramech/terrain/hillshade.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "terramech/error.hpp"

namespace terramech {

std::vector<std::uint8_t> hillshade(const HeightGrid& grid, double azimuth, double altitude) {
  const GridGeometry& g = grid.geometry;
  const double zenith = std::numbers::pi / 2.0 - altitude;
  const double cos_z = std::cos(zenith);
  const double sin_z = std::sin(zenith);
  std::vector<std::uint8_t> out(g.cells());
  for (std::size_t r = 0; r < g.rows; ++r) {
    const std::size_t n = r > 0 ? r - 1 : 0;            // the row to the north
    const std::size_t s = std::min(g.rows - 1, r + 1);  // to the south
    for (std::size_t c = 0; c < g.columns; ++c) {
      const std::size_t w = c > 0 ? c - 1 : 0;               // the column to the west
      const std::size_t e = std::min(g.columns - 1, c + 1);  // to the east
      const double z = grid.at(c, r);
      if (std::isnan(z)) {  // a hole: no shade (shaded_rgb colours it)
        out[g.index(c, r)] = 0;
        continue;
      }
      // A neighbour in a hole counts at the centre's height: the hole's rim shades as a plateau.
      const auto at = [&](std::size_t cc, std::size_t rr) {
        const double v = grid.at(cc, rr);
        return std::isnan(v) ? z : v;
      };
      const double a = at(w, n), b = at(c, n), cc = at(e, n);
      const double d = at(w, r), f = at(e, r);
      const double gg = at(w, s), h = at(c, s), i = at(e, s);
      const double dzdx = ((cc + 2.0 * f + i) - (a + 2.0 * d + gg)) / (8.0 * g.cell_x);
      const double dzdy = ((a + 2.0 * b + cc) - (gg + 2.0 * h + i)) / (8.0 * g.cell_y);
      const double slope = std::atan(std::hypot(dzdx, dzdy));
      // The downslope direction (-grad z) as an azimuth: atan2(east, north).
      const double aspect = std::atan2(-dzdx, -dzdy);
      const double lit =
          cos_z * std::cos(slope) + sin_z * std::sin(slope) * std::cos(azimuth - aspect);
      out[g.index(c, r)] =
          static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(lit, 0.0, 1.0)));
    }
  }
  return out;
}

std::vector<std::uint8_t> shaded_rgb(const HeightGrid& grid, const SoilMap* soils) {
  const GridGeometry& g = grid.geometry;
  if (soils != nullptr && (soils->geometry.columns != g.columns || soils->geometry.rows != g.rows ||
                           soils->cells.size() != g.cells())) {
    throw InputError("the soil map has " + std::to_string(soils->geometry.columns) + " x " +
                     std::to_string(soils->geometry.rows) + " cells, the DEM " +
                     std::to_string(g.columns) + " x " + std::to_string(g.rows));
  }
  const std::vector<std::uint8_t> grey = hillshade(grid);
  std::vector<std::uint8_t> rgb(3 * grey.size());
  for (std::size_t k = 0; k < grey.size(); ++k) {
    if (std::isnan(grid.heights[k])) {  // a hole
      rgb[3 * k] = kNodataColour[0];
      rgb[3 * k + 1] = kNodataColour[1];
      rgb[3 * k + 2] = kNodataColour[2];
      continue;
    }
    if (soils == nullptr) {
      rgb[3 * k] = rgb[3 * k + 1] = rgb[3 * k + 2] = grey[k];
      continue;
    }
    const auto& colour = soil_colour(soils->cells[k]);
    for (std::size_t ch = 0; ch < 3; ++ch) {
      rgb[3 * k + ch] = static_cast<std::uint8_t>((grey[k] * colour[ch] + 127) / 255);
    }
  }
  return rgb;
}

std::size_t downsample_factor(const GridGeometry& g, std::size_t max_side) {
  if (max_side == 0) throw InputError("downsampling to 0 cells");
  const std::size_t longer = std::max(g.columns, g.rows);
  return std::max<std::size_t>(1, (longer + max_side - 1) / max_side);
}

namespace {

GridGeometry shrunk(const GridGeometry& g, std::size_t factor) {
  if (factor == 0) throw InputError("downsampling by a factor of 0");
  GridGeometry out = g;
  out.columns = (g.columns + factor - 1) / factor;
  out.rows = (g.rows + factor - 1) / factor;
  out.cell_x = g.cell_x * static_cast<double>(factor);
  out.cell_y = g.cell_y * static_cast<double>(factor);
  return out;
}

}  // namespace

HeightGrid downsample(const HeightGrid& grid, std::size_t factor) {
  const GridGeometry& g = grid.geometry;
  HeightGrid out{shrunk(g, factor), {}};
  if (factor == 1) return grid;
  std::vector<double> sum(out.geometry.cells(), 0.0);
  std::vector<std::size_t> count(out.geometry.cells(), 0);
  for (std::size_t r = 0; r < g.rows; ++r) {
    for (std::size_t c = 0; c < g.columns; ++c) {
      const std::size_t k = out.geometry.index(c / factor, r / factor);
      if (std::isnan(grid.at(c, r))) continue;  // holes: the mean of the rest
      sum[k] += grid.at(c, r);
      ++count[k];
    }
  }
  out.heights.resize(sum.size());
  for (std::size_t k = 0; k < sum.size(); ++k) {
    out.heights[k] = count[k] > 0 ? sum[k] / static_cast<double>(count[k])
                                  : std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

SoilMap downsample(const SoilMap& map, std::size_t factor) {
  const GridGeometry& g = map.geometry;
  SoilMap out{shrunk(g, factor), {}, map.soils};
  if (factor == 1) return map;
  out.cells.resize(out.geometry.cells());
  for (std::size_t r = 0; r < out.geometry.rows; ++r) {
    for (std::size_t c = 0; c < out.geometry.columns; ++c) {
      out.cells[out.geometry.index(c, r)] = map.cells[g.index(c * factor, r * factor)];
    }
  }
  return out;
}

}  // namespace terramech
