#include "terramech/terrain/fbm.hpp"

#include <cmath>
#include <string>

#include "terrain/spectral_field.hpp"
#include "terramech/error.hpp"
#include "terramech/io/format.hpp"
#include "terramech/numerics/random.hpp"

namespace terramech {
namespace {

std::size_t cells_along(double size, double resolution, const char* axis) {
  if (!(size > 0.0) || !std::isfinite(size)) {
    throw InputError(std::string("terrain size ") + axis + " must be positive, got " +
                     format_number(size) + " m");
  }
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw InputError("terrain resolution must be positive, got " + format_number(resolution) +
                     " m");
  }
  const double n = std::round(size / resolution);
  if (n < 2.0) {
    throw InputError("terrain resolution " + format_number(resolution) +
                     " m is coarser than half the size " + axis + " " + format_number(size) +
                     " m (at least 2 cells are needed)");
  }
  if (n > static_cast<double>(kMaxGridCells)) {
    throw InputError("terrain of " + format_number(size) + " m at " + format_number(resolution) +
                     " m has too many cells");
  }
  return static_cast<std::size_t>(n);
}

}  // namespace

GridGeometry fbm_geometry(const FbmOptions& o) {
  if (!(o.hurst > 0.0 && o.hurst < 1.0)) {
    throw InputError("FbmOptions::hurst: the Hurst exponent must be in (0, 1), got " +
                     format_number(o.hurst));
  }
  if (!(o.rms >= 0.0) || !std::isfinite(o.rms)) {
    throw InputError("RMS height must be zero or positive, got " + format_number(o.rms) + " m");
  }
  GridGeometry g;
  g.columns = cells_along(o.size_x, o.resolution, "x");
  g.rows = cells_along(o.size_y, o.resolution, "y");
  if (static_cast<double>(g.columns) * static_cast<double>(g.rows) >
      static_cast<double>(kMaxGridCells)) {
    throw InputError("terrain of " + std::to_string(g.columns) + " x " + std::to_string(g.rows) +
                     " cells is larger than the limit of " + std::to_string(kMaxGridCells) +
                     " cells (8192 x 8192)");
  }
  g.cell_x = o.resolution;
  g.cell_y = o.resolution;
  g.x_min = 0.0;
  g.y_max = g.height();
  return g;
}

HeightGrid generate_fbm(const FbmOptions& o) {
  HeightGrid grid;
  grid.geometry = fbm_geometry(o);
  const GridGeometry& g = grid.geometry;
  TerrainRandom random(o.seed, TerrainStream::fbm);
  // Standard deviation f^-(H+1) = (f^2)^(-(H+1)/2).
  const double power = -0.5 * (o.hurst + 1.0);
  grid.heights = detail::spectral_field(
      g.columns, g.rows, g.cell_x, g.cell_y, [power](double f2) { return std::pow(f2, power); },
      random);
  const double rms = remove_mean_plane(grid);
  const double scale = rms > 0.0 ? o.rms / rms : 0.0;
  for (double& z : grid.heights)
    z *= scale;
  return grid;
}

namespace {

struct Plane {
  double mean = 0.0;
  double slope_x = 0.0;  // per column
  double slope_y = 0.0;  // per row
  double centre_x = 0.0;
  double centre_y = 0.0;
};

// On a full regular grid the centred column and row indices are orthogonal, so the
// least-squares plane separates into a mean and two one-dimensional regressions.
Plane fit_plane(const HeightGrid& grid) {
  const GridGeometry& g = grid.geometry;
  Plane p;
  p.centre_x = 0.5 * static_cast<double>(g.columns - 1);
  p.centre_y = 0.5 * static_cast<double>(g.rows - 1);
  double sum = 0.0;
  double sum_x = 0.0;
  double sum_y = 0.0;
  for (std::size_t r = 0; r < g.rows; ++r) {
    const double dy = static_cast<double>(r) - p.centre_y;
    double row_sum = 0.0;
    double row_x = 0.0;
    const double* z = &grid.heights[r * g.columns];
    for (std::size_t c = 0; c < g.columns; ++c) {
      row_sum += z[c];
      row_x += (static_cast<double>(c) - p.centre_x) * z[c];
    }
    sum += row_sum;
    sum_x += row_x;
    sum_y += dy * row_sum;
  }
  const auto n = static_cast<double>(g.columns);
  const auto m = static_cast<double>(g.rows);
  p.mean = sum / (n * m);
  // Sum of (c - centre)^2 over a row is n (n^2 - 1) / 12.
  const double sxx = m * n * (n * n - 1.0) / 12.0;
  const double syy = n * m * (m * m - 1.0) / 12.0;
  p.slope_x = sxx > 0.0 ? sum_x / sxx : 0.0;
  p.slope_y = syy > 0.0 ? sum_y / syy : 0.0;
  return p;
}

// Calls f(residual, z) for every cell, z the cell's height, residual its height above the plane.
template <class Height, class F>
double sum_squared_residuals(Height* heights, const GridGeometry& g, const Plane& p, F&& f) {
  double sum_sq = 0.0;
  for (std::size_t r = 0; r < g.rows; ++r) {
    const double base = p.mean + p.slope_y * (static_cast<double>(r) - p.centre_y);
    Height* z = heights + r * g.columns;
    for (std::size_t c = 0; c < g.columns; ++c) {
      const double d = z[c] - base - p.slope_x * (static_cast<double>(c) - p.centre_x);
      sum_sq += d * d;
      f(d, z[c]);
    }
  }
  return sum_sq;
}

}  // namespace

double remove_mean_plane(HeightGrid& grid) {
  const Plane p = fit_plane(grid);
  const double sum_sq = sum_squared_residuals(grid.heights.data(), grid.geometry, p,
                                              [](double d, double& z) { z = d; });
  return std::sqrt(sum_sq / static_cast<double>(grid.geometry.cells()));
}

double rms_about_mean_plane(const HeightGrid& grid) {
  if (const std::size_t holes = grid.nodata_count(); holes > 0) {
    // With holes: the least-squares plane z = a + b c + d r over the cells with a height, by
    // its 3 x 3 normal equations (Cramer's rule), about the centre of the grid.
    const GridGeometry& g = grid.geometry;
    const double cx = 0.5 * static_cast<double>(g.columns - 1);
    const double cy = 0.5 * static_cast<double>(g.rows - 1);
    double n = 0, su = 0, sv = 0, suu = 0, svv = 0, suv = 0, sz = 0, suz = 0, svz = 0;
    for (std::size_t r = 0; r < g.rows; ++r) {
      for (std::size_t c = 0; c < g.columns; ++c) {
        const double z = grid.at(c, r);
        if (std::isnan(z)) continue;
        const double u = static_cast<double>(c) - cx, v = static_cast<double>(r) - cy;
        n += 1;
        su += u;
        sv += v;
        suu += u * u;
        svv += v * v;
        suv += u * v;
        sz += z;
        suz += u * z;
        svz += v * z;
      }
    }
    const auto det3 = [](double a, double b, double c, double d, double e, double f, double gg,
                         double h, double i) {
      return a * (e * i - f * h) - b * (d * i - f * gg) + c * (d * h - e * gg);
    };
    const double det = det3(n, su, sv, su, suu, suv, sv, suv, svv);
    double a = sz / n, b = 0.0, d = 0.0;
    if (std::fabs(det) > 1e-12 * std::max(1.0, n * suu * svv)) {
      a = det3(sz, su, sv, suz, suu, suv, svz, suv, svv) / det;
      b = det3(n, sz, sv, su, suz, suv, sv, svz, svv) / det;
      d = det3(n, su, sz, su, suu, suz, sv, suv, svz) / det;
    }
    double sum_sq = 0.0;
    for (std::size_t r = 0; r < g.rows; ++r) {
      for (std::size_t c = 0; c < g.columns; ++c) {
        const double z = grid.at(c, r);
        if (std::isnan(z)) continue;
        const double e =
            z - a - b * (static_cast<double>(c) - cx) - d * (static_cast<double>(r) - cy);
        sum_sq += e * e;
      }
    }
    return std::sqrt(sum_sq / static_cast<double>(g.cells() - holes));
  }
  const Plane p = fit_plane(grid);
  const double sum_sq =
      sum_squared_residuals(grid.heights.data(), grid.geometry, p, [](double, double) {});
  return std::sqrt(sum_sq / static_cast<double>(grid.geometry.cells()));
}

}  // namespace terramech
