#pragma once
/// @file fbm.hpp
/// Fractional Brownian motion height fields by spectral synthesis (RSVE section 3; Saupe 1988,
/// "Algorithms for random fractals", in The Science of Fractal Images): complex Gaussian
/// coefficients (Rayleigh amplitude, uniform phase) of standard deviation `f^-(H+1)` in 2-D
/// (power `f^-(2H+2)`), an inverse FFT (FFTW3), the mean plane removed and the field scaled to
/// the requested RMS height. The field is synthesised on a grid about 1.5 times larger in each
/// direction and cropped, so that its edges are not periodic. docs/terrain.md.

#include <cstdint>

#include "terramech/terrain/grid.hpp"

namespace terramech {

/// What to generate. Lengths in [m].
struct FbmOptions {
  double size_x = 64.0;      ///< east-west extent [m]
  double size_y = 64.0;      ///< north-south extent [m]
  double resolution = 0.05;  ///< cell size [m]
  double hurst = 0.7;        ///< Hurst exponent H in (0, 1); fractal dimension 3 - H
  double rms = 0.2;          ///< RMS height after removing the mean plane [m], >= 0
  std::uint64_t seed = 7;    ///< seed of the fBm stream (terramech/numerics/random.hpp)
};

/// The grid of `options`: round(size / resolution) cells each way, lower-left corner (0, 0).
/// @throws InputError for a size or resolution that is not positive and finite, a resolution
///   coarser than half the size (fewer than 2 cells), more than kMaxGridCells cells, H outside
///   (0, 1), or a negative RMS
[[nodiscard]] GridGeometry fbm_geometry(const FbmOptions& options);

/// An fBm height field [m] with zero mean plane and RMS height `options.rms`.
/// @throws InputError as fbm_geometry
[[nodiscard]] HeightGrid generate_fbm(const FbmOptions& options);

/// The least-squares plane `a + b x + c y` of a grid, subtracted in place; returns the RMS
/// height about it [m].
double remove_mean_plane(HeightGrid& grid);

/// The RMS height of a grid about its least-squares plane [m] (the grid is not changed).
[[nodiscard]] double rms_about_mean_plane(const HeightGrid& grid);

}  // namespace terramech
