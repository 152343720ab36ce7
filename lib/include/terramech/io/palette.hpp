#pragma once
/// @file palette.hpp
/// The colours shared by terramech's pictures, in one place: the qualitative series colours of
/// the plots and the sequential viridis scale of the maps and the 3-D view (written into the
/// 3-D view's page, so its script and the C++ maps draw the same scale). Colours with one user
/// stay with it (the map's verdicts, the feasible region's fill).

#include <array>
#include <cstdint>

namespace terramech::io {

/// Twelve qualitative colours as CSS: Tableau 10 (Stone 2007; matplotlib's default cycle, its
/// first eight in the order the pages have always used), then black and Kelly's (1965) strong
/// yellow. Plots draw series beyond twelve with them again, dashed, then dotted.
inline constexpr std::array<const char*, 12> kSeriesColours = {
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
    "#e377c2", "#17becf", "#bcbd22", "#7f7f7f", "#000000", "#f3c300"};

/// Viridis (van der Walt and Smith 2015) at five evenly spaced stops, RGB in [0, 1]: entries 0,
/// 64, 128, 192 and 255 of matplotlib's 256-colour table (#440154, #3B528B, #21918C, #5EC962,
/// #FDE725).
inline constexpr std::array<std::array<double, 3>, 5> kViridisStops = {
    {{0.267004, 0.004874, 0.329415},
     {0.229739, 0.322361, 0.545706},
     {0.127568, 0.566949, 0.550556},
     {0.369214, 0.788888, 0.382914},
     {0.993248, 0.906157, 0.143936}}};

/// The viridis colour of `u` in [0, 1] (clamped; NaN is 0.5) as 8-bit RGB: linear between the
/// five stops of kViridisStops, each channel rounded to the nearest of 0 to 255.
[[nodiscard]] std::array<std::uint8_t, 3> viridis(double u);

}  // namespace terramech::io
