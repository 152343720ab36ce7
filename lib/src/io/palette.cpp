#include "terramech/io/palette.hpp"

#include <algorithm>
#include <cmath>

namespace terramech::io {

std::array<std::uint8_t, 3> viridis(double u) {
  constexpr double last = static_cast<double>(kViridisStops.size() - 1);
  const double t = std::clamp(std::isnan(u) ? 0.5 : u, 0.0, 1.0) * last;
  const auto i = static_cast<std::size_t>(std::min(last - 1.0, std::floor(t)));
  const double f = t - static_cast<double>(i);
  std::array<std::uint8_t, 3> out{};
  for (std::size_t c = 0; c < 3; ++c) {
    const double v = kViridisStops[i][c] + f * (kViridisStops[i + 1][c] - kViridisStops[i][c]);
    out[c] = static_cast<std::uint8_t>(std::lround(255.0 * v));
  }
  return out;
}

}  // namespace terramech::io
