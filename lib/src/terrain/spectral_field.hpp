#pragma once
// Random Gaussian fields by spectral synthesis: the one FFT of the terrain layer (FFTW3).

#include <cstddef>
#include <functional>
#include <vector>

#include "terramech/numerics/random.hpp"

namespace terramech::detail {

/// The smallest size >= n of the form 2^a 3^b 5^c 7^d (fast for FFTW).
[[nodiscard]] std::size_t fft_friendly_size(std::size_t n);

/// A real field of `columns` x `rows` cells (row-major), cropped from a periodic field of at
/// least 1.5 times the size each way whose Fourier coefficients are complex Gaussian with
/// standard deviation `amplitude(f^2)` at the squared frequency f^2 [1/m^2] (cell size `cell_x`
/// by `cell_y` [m]); the zero frequency has amplitude 0. Units are arbitrary: callers rescale.
[[nodiscard]] std::vector<double> spectral_field(std::size_t columns, std::size_t rows,
                                                 double cell_x, double cell_y,
                                                 const std::function<double(double)>& amplitude,
                                                 TerrainRandom& random);

}  // namespace terramech::detail
