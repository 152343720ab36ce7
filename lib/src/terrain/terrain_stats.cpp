#include "terramech/terrain/terrain_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/terrain/fbm.hpp"

namespace terramech {
namespace {

// Lags of about sqrt(2) steps: 1, 2, 3, 4, 6, 8, 11, 16, 23, 32, ... cells, up to `n / 4`.
std::vector<std::size_t> lags(std::size_t n) {
  std::vector<std::size_t> out;
  for (int k = 0;; ++k) {
    const auto m = static_cast<std::size_t>(std::lround(std::pow(2.0, 0.5 * k)));
    if (4 * m > n) break;
    if (out.empty() || out.back() != m) out.push_back(m);
  }
  return out;
}

// Mean squared height difference at lag `m` cells along x (rows) or y (columns).
double structure_function(const HeightGrid& grid, std::size_t m, bool along_x) {
  const GridGeometry& g = grid.geometry;
  const double* z = grid.heights.data();
  double sum = 0.0;
  std::size_t count = 0;
  if (along_x) {
    for (std::size_t r = 0; r < g.rows; ++r) {
      const double* row = z + r * g.columns;
      for (std::size_t c = 0; c + m < g.columns; ++c) {
        const double d = row[c + m] - row[c];
        if (std::isnan(d)) continue;  // a pair with a hole
        sum += d * d;
        ++count;
      }
    }
  } else {
    for (std::size_t r = 0; r + m < g.rows; ++r) {
      const double* a = z + r * g.columns;
      const double* b = a + m * g.columns;
      for (std::size_t c = 0; c < g.columns; ++c) {
        const double d = b[c] - a[c];
        if (std::isnan(d)) continue;
        sum += d * d;
        ++count;
      }
    }
  }
  return count > 0 ? sum / static_cast<double>(count) : -1.0;  // -1: no pair without a hole
}

double quantile(std::vector<float>& v, double p) {
  const auto k = static_cast<std::size_t>(std::floor(p * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return static_cast<double>(v[k]);
}

}  // namespace

double max_slope_baseline(const GridGeometry& g) {
  return 0.5 * std::min(g.width(), g.height());
}

double default_slope_baseline(const GridGeometry& g) {
  return std::min(std::max(1.0, 2.0 * std::max(g.cell_x, g.cell_y)), max_slope_baseline(g));
}

std::vector<float> slope_map(const HeightGrid& grid, double baseline) {
  const GridGeometry& g = grid.geometry;
  const auto half = [](double b, double cell) {
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.5 * b / cell)));
  };
  const std::size_t kx = half(baseline, g.cell_x);
  const std::size_t ky = half(baseline, g.cell_y);
  std::vector<float> slopes(g.cells());
  for (std::size_t r = 0; r < g.rows; ++r) {
    const std::size_t up = r >= ky ? r - ky : 0;
    const std::size_t down = std::min(g.rows - 1, r + ky);
    const double sy = static_cast<double>(down - up) * g.cell_y;
    for (std::size_t c = 0; c < g.columns; ++c) {
      const std::size_t left = c >= kx ? c - kx : 0;
      const std::size_t right = std::min(g.columns - 1, c + kx);
      const double sx = static_cast<double>(right - left) * g.cell_x;
      if (!grid.has(c, r)) {  // a hole has no slope (its neighbours' differences do not see it)
        slopes[g.index(c, r)] = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      const double gx = (grid.at(right, r) - grid.at(left, r)) / sx;
      const double gy = (grid.at(c, up) - grid.at(c, down)) / sy;
      slopes[g.index(c, r)] = static_cast<float>(std::atan(std::hypot(gx, gy)));
    }
  }
  return slopes;
}

TerrainStatistics terrain_statistics(const HeightGrid& grid, double slope_baseline) {
  const GridGeometry& g = grid.geometry;
  if (g.columns < 4 || g.rows < 4) {
    throw InputError("terrain statistics need at least 4 x 4 cells, got " +
                     std::to_string(g.columns) + " x " + std::to_string(g.rows));
  }
  TerrainStatistics s;
  const double longest = max_slope_baseline(g);
  if (slope_baseline == 0.0) {
    slope_baseline = default_slope_baseline(g);
    s.slope_baseline_shortened = slope_baseline < std::max(1.0, 2.0 * std::max(g.cell_x, g.cell_y));
  }
  if (!(slope_baseline > 0.0) || !(slope_baseline <= longest)) {
    throw InputError("slope baseline must be in (0, " + format_number(longest) +
                     "] m (half the shorter side of the " + format_number(g.width()) + " m x " +
                     format_number(g.height()) + " m DEM), got " + format_number(slope_baseline) +
                     " m");
  }
  s.geometry = g;
  // Over the cells with a height: the holes (NaN) are left out of every statistic.
  s.nodata_cells = grid.nodata_count();
  if (s.nodata_cells == g.cells()) throw InputError("terrain statistics: every cell is nodata");
  s.min_height = std::numeric_limits<double>::infinity();
  s.max_height = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (const double z : grid.heights) {
    if (std::isnan(z)) continue;
    s.min_height = std::min(s.min_height, z);
    s.max_height = std::max(s.max_height, z);
    sum += z;
  }
  s.mean_height = sum / static_cast<double>(g.cells() - s.nodata_cells);
  s.rms_height = rms_about_mean_plane(grid);

  s.hurst_lag_min = 2.0 * std::max(g.cell_x, g.cell_y);
  s.hurst_lag_max = std::min(g.width(), g.height()) / 8.0;
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  int n = 0;
  for (const bool along_x : {true, false}) {
    const double cell = along_x ? g.cell_x : g.cell_y;
    for (const std::size_t m : lags(along_x ? g.columns : g.rows)) {
      const double lag = static_cast<double>(m) * cell;
      const double sf = structure_function(grid, m, along_x);
      if (sf < 0.0) continue;  // every pair at this lag has a hole
      s.roughness.push_back({lag, std::sqrt(sf), along_x ? 'x' : 'y'});
      if (lag >= s.hurst_lag_min * (1 - 1e-9) && lag <= s.hurst_lag_max && sf > 0.0) {
        const double u = std::log(lag);
        const double v = std::log(sf);
        sx += u;
        sy += v;
        sxx += u * u;
        sxy += u * v;
        ++n;
      }
    }
  }
  const double den = n * sxx - sx * sx;
  if (n >= 2 && den > 0.0) {
    s.hurst = 0.5 * (n * sxy - sx * sy) / den;
  } else if (s.hurst_lag_max < s.hurst_lag_min * (1 - 1e-9)) {
    s.hurst_missing =
        "the grid is too small: no lag lies between two cells and an eighth of its "
        "shorter side";
  } else {
    s.hurst_missing = n == 0 ? "no lag between two cells and an eighth of the shorter side has "
                               "height differences (a flat grid, or holes at every pair)"
                             : "only one lag lies between two cells and an eighth of the shorter "
                               "side";
  }

  s.slope_baseline = slope_baseline;
  std::vector<float> slopes = slope_map(grid, slope_baseline);
  std::erase_if(slopes, [](float v) { return std::isnan(v); });  // at and beside the holes
  if (slopes.empty()) {
    throw InputError("terrain statistics: no cell has heights over the slope baseline around it");
  }
  s.slope_max = static_cast<double>(*std::max_element(slopes.begin(), slopes.end()));
  s.slope_p95 = quantile(slopes, 0.95);
  s.slope_p50 = quantile(slopes, 0.50);
  return s;
}

}  // namespace terramech
