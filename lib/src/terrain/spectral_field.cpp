#include "terrain/spectral_field.hpp"

#include <fftw3.h>

#include <cmath>
#include <complex>
#include <memory>
#include <mutex>
#include <new>

namespace terramech::detail {
namespace {

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};

// FFTW's planner is not thread-safe; execution is.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

bool smooth(std::size_t n) {
  for (const std::size_t p : {2U, 3U, 5U, 7U}) {
    while (n % p == 0)
      n /= p;
  }
  return n == 1;
}

}  // namespace

std::size_t fft_friendly_size(std::size_t n) {
  if (n < 2) return 2;
  while (!smooth(n))
    ++n;
  return n;
}

std::vector<double> spectral_field(std::size_t columns, std::size_t rows, double cell_x,
                                   double cell_y, const std::function<double(double)>& amplitude,
                                   TerrainRandom& random) {
  const std::size_t px = fft_friendly_size((3 * columns + 1) / 2);
  const std::size_t py = fft_friendly_size((3 * rows + 1) / 2);
  const std::size_t half = px / 2 + 1;  // complex columns of the r2c layout
  const std::size_t stride = 2 * half;  // doubles per row of the in-place real layout
  std::unique_ptr<double, FftwFree> buffer(
      static_cast<double*>(fftw_malloc(sizeof(double) * stride * py)));
  if (!buffer) throw std::bad_alloc();
  auto* spectrum = reinterpret_cast<fftw_complex*>(buffer.get());

  fftw_plan plan = nullptr;
  {
    const std::lock_guard lock(planner_mutex());
    plan = fftw_plan_dft_c2r_2d(static_cast<int>(py), static_cast<int>(px), spectrum, buffer.get(),
                                FFTW_ESTIMATE);
  }
  if (plan == nullptr) throw std::bad_alloc();

  const double dfx = 1.0 / (static_cast<double>(px) * cell_x);
  const double dfy = 1.0 / (static_cast<double>(py) * cell_y);
  const bool nyquist_column = px % 2 == 0;
  for (std::size_t j = 0; j < py; ++j) {
    const double ky =
        j <= py / 2 ? static_cast<double>(j) : static_cast<double>(j) - static_cast<double>(py);
    const double fy2 = (ky * dfy) * (ky * dfy);
    for (std::size_t i = 0; i < half; ++i) {
      const double fx = static_cast<double>(i) * dfx;
      const double f2 = fx * fx + fy2;
      const auto [g1, g2] = random.normal_pair();
      const double a = f2 > 0.0 ? amplitude(f2) : 0.0;
      fftw_complex& c = spectrum[j * half + i];
      c[0] = a * g1;
      c[1] = a * g2;
    }
    // The columns kx = 0 and kx = px/2 are their own mirror: Hermitian in ky.
    for (std::size_t i = 0; i < half; i += nyquist_column ? half - 1 : half) {
      fftw_complex& c = spectrum[j * half + i];
      const std::size_t mirror = (py - j) % py;
      if (mirror == j) {
        c[1] = 0.0;
      } else if (mirror < j) {
        const fftw_complex& m = spectrum[mirror * half + i];
        c[0] = m[0];
        c[1] = -m[1];
      }
    }
  }
  fftw_execute(plan);
  {
    const std::lock_guard lock(planner_mutex());
    fftw_destroy_plan(plan);
  }

  std::vector<double> field(columns * rows);
  const double* real = buffer.get();
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns; ++c)
      field[r * columns + c] = real[r * stride + c];
  }
  return field;
}

}  // namespace terramech::detail
