#pragma once
/// @file terrain_stats.hpp
/// What a DEM is like, in the figures its generator takes and a rover engineer reads: RMS
/// height about the mean plane, the Hurst exponent from the variogram (models.md section 13:
/// `E[(z(x+L) - z(x))^2] ~ L^(2H)`), slope percentiles over a baseline, RMS height
/// differences at lags, and crater and rock counts per size bin against their laws.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "terramech/terrain/grid.hpp"

namespace terramech {

/// The structure function at one lag, along one grid axis.
struct LagRoughness {
  double lag = 0.0;             ///< [m]
  double rms_difference = 0.0;  ///< sqrt(E[(z(x+L) - z(x))^2]) [m]
  char axis = 'x';              ///< 'x' (along rows) or 'y' (along columns)
};

struct TerrainStatistics {
  GridGeometry geometry;
  std::size_t nodata_cells = 0;  ///< cells without a height, left out of every statistic
  double min_height = 0.0;       ///< [m]
  double max_height = 0.0;       ///< [m]
  double mean_height = 0.0;      ///< [m]
  double rms_height = 0.0;       ///< about the least-squares plane [m]
  /// Half the least-squares slope of ln S(L) against ln L over [hurst_lag_min, hurst_lag_max];
  /// empty when fewer than two lags in that range have height differences (a grid under 24
  /// cells a side, whose range is empty or holds one lag, or a flat one): see hurst_missing.
  std::optional<double> hurst;
  /// Why `hurst` is empty, one phrase ("" when it has a value).
  std::string hurst_missing;
  double hurst_lag_min = 0.0;   ///< [m]
  double hurst_lag_max = 0.0;   ///< [m]
  double slope_baseline = 0.0;  ///< the distance slopes are measured over [m]
  /// True when the baseline is the default, shortened to half the raster's shorter side (a
  /// DEM smaller than twice the 1 m or two-cell default).
  bool slope_baseline_shortened = false;
  double slope_p50 = 0.0;               ///< median slope [rad]
  double slope_p95 = 0.0;               ///< [rad]
  double slope_max = 0.0;               ///< [rad]
  std::vector<LagRoughness> roughness;  ///< at lags of 1, 2, 4, ... cells up to a quarter
                                        ///< of the raster, both axes
};

/// The default slope baseline of a grid: 1 m, or two cells when they are larger, but at most
/// half the grid's shorter side (width or height) [m].
[[nodiscard]] double default_slope_baseline(const GridGeometry& g);

/// The longest slope baseline terrain_statistics allows on `g`: half its shorter side [m].
[[nodiscard]] double max_slope_baseline(const GridGeometry& g);

/// The statistics of `grid`, slopes over `slope_baseline` [m] (0: the default). The Hurst
/// exponent is fitted over lags from 2 cells to an eighth of the smaller extent, where the
/// spectral synthesis is scale-free (docs/terrain.md). Slope at a cell is the steepest,
/// `atan |grad z|`, with the gradient by central differences over the baseline (one-sided at
/// the edges).
/// Holes (NaN) are left out of every statistic.
/// @throws InputError for a grid with fewer than 4 cells along an axis, every cell a hole, no
///   cell with heights over the baseline around it, or a baseline that is not positive or
///   longer than max_slope_baseline (the message names both)
[[nodiscard]] TerrainStatistics terrain_statistics(const HeightGrid& grid,
                                                   double slope_baseline = 0.0);

/// The steepest slope of every cell [rad] over `baseline` [m], as terrain_statistics measures it;
/// NaN for a cell whose stencil (itself and the cells `baseline / 2` away) has a hole.
[[nodiscard]] std::vector<float> slope_map(const HeightGrid& grid, double baseline);

/// Observed against expected counts in one size bin.
struct SizeBin {
  double d_min = 0.0;  ///< [m]
  double d_max = 0.0;  ///< [m]
  std::uint64_t observed = 0;
  double expected = 0.0;  ///< from the law, over the site's area
};

/// Factor-of-two diameter bins from `d_min` to `d_max` [m] (the last one shorter), with the
/// observed count among `diameters` and `expected(lo, hi)`, the law's expected number.
template <class Expected>
[[nodiscard]] std::vector<SizeBin> size_bins(const std::vector<double>& diameters, double d_min,
                                             double d_max, Expected&& expected) {
  std::vector<SizeBin> bins;
  for (double lo = d_min; lo < d_max * (1.0 - 1e-12); lo *= 2.0) {
    SizeBin b;
    b.d_min = lo;
    b.d_max = lo * 2.0 < d_max ? lo * 2.0 : d_max;
    for (const double d : diameters)
      b.observed += (d >= b.d_min && d < b.d_max) ? 1U : 0U;
    b.expected = expected(b.d_min, b.d_max);
    bins.push_back(b);
  }
  return bins;
}

}  // namespace terramech
