#pragma once
/// @file roundoff.hpp
/// Round-off shown as 0 in the text outputs (README, "Formats"): a figure below a billionth of
/// the scale of the data it comes from (the weight for a force, the height range for a mean
/// height) is the arithmetic's residue, not a result, and the text prints 0 for it. Files read
/// by programs (CSV, JSON) keep the exact value.

#include <cmath>

namespace terramech {

/// The relative size below which a figure is round-off of its scale: 1e-9.
inline constexpr double kRoundoff = 1e-9;

/// `v` [any unit], or 0 when |v| is below `relative` [-] times |scale| [the same unit]: kRoundoff
/// for figures computed in double precision, the data's own resolution for figures of data
/// stored with less (a DEM's Float32 heights: std::numeric_limits<float>::epsilon()).
[[nodiscard]] inline double without_roundoff(double v, double scale, double relative = kRoundoff) {
  return std::abs(v) < relative * std::abs(scale) ? 0.0 : v;
}

}  // namespace terramech
