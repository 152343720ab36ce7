#pragma once
/// @file hillshade.hpp
/// Shaded relief of a DEM (docs/terrain.md, "Rendering"): the standard hillshade, optionally
/// coloured by a soil map, and the block-averaging that shrinks a raster for a web page.
///
/// The hillshade follows Horn, B. K. P. (1981), "Hill shading and the reflectance map",
/// Proceedings of the IEEE 69(1), 14-47: the gradient of each cell from its 3 x 3 neighbourhood
/// (Horn's weights 1, 2, 1), and a Lambertian surface lit by a distant sun,
///
///     I = cos(Z) cos(S) + sin(Z) sin(S) cos(A - aspect),
///
/// with Z the sun's zenith angle (90 deg - altitude), A its azimuth (clockwise from north),
/// S the slope `atan |grad z|` and `aspect` the azimuth the cell faces (its downslope
/// direction, clockwise from north). I is clipped to [0, 1] and the grey value is
/// `round(255 I)`.

#include <array>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include "terramech/terrain/grid.hpp"

namespace terramech {

/// The default sun: from the north-west (azimuth 315 deg, clockwise from north) [rad].
inline constexpr double kDefaultSunAzimuth = 315.0 * std::numbers::pi / 180.0;
/// The default sun's altitude above the horizon (45 deg) [rad].
inline constexpr double kDefaultSunAltitude = 45.0 * std::numbers::pi / 180.0;

/// The hillshade of every cell, row-major, 0 (unlit) to 255 (facing the sun).
///
/// Gradient by Horn's (1981) 3 x 3 operator: with the neighbourhood
/// `a b c / d e f / g h i` (row 0, the top, is north),
/// `dz/dx = ((c + 2f + i) - (a + 2d + g)) / (8 cell_x)` (x east) and
/// `dz/dy = ((a + 2b + c) - (g + 2h + i)) / (8 cell_y)` (y north). Beyond the raster's edge
/// the border cell is replicated. Cells need not be square. A hole (NaN) gets 0; a neighbour
/// in a hole counts at the centre cell's height.
/// @param azimuth the sun's azimuth [rad], clockwise from north
/// @param altitude the sun's altitude above the horizon [rad]
[[nodiscard]] std::vector<std::uint8_t> hillshade(const HeightGrid& grid,
                                                  double azimuth = kDefaultSunAzimuth,
                                                  double altitude = kDefaultSunAltitude);

/// The soil palette: the Okabe-Ito colour-blind-safe colours (Okabe and Ito 2008, "Color
/// Universal Design") without black, in their published order: orange, sky blue, bluish green,
/// yellow, blue, vermillion, reddish purple. Soil index i has colour `i % 7`.
inline constexpr std::array<std::array<std::uint8_t, 3>, 7> kSoilPalette{{
    {0xE6, 0x9F, 0x00},  // orange
    {0x56, 0xB4, 0xE9},  // sky blue
    {0x00, 0x9E, 0x73},  // bluish green
    {0xF0, 0xE4, 0x42},  // yellow
    {0x00, 0x72, 0xB2},  // blue
    {0xD5, 0x5E, 0x00},  // vermillion
    {0xCC, 0x79, 0xA7},  // reddish purple
}};

/// The colour of a hole (a nodata cell) in every picture: magenta, which neither the soil
/// palette nor a grey relief has.
inline constexpr std::array<std::uint8_t, 3> kNodataColour{0xE0, 0x00, 0xE0};

/// The palette colour of soil index `index`.
[[nodiscard]] inline const std::array<std::uint8_t, 3>& soil_colour(std::size_t index) {
  return kSoilPalette[index % kSoilPalette.size()];
}

/// The shaded relief as RGB, 3 bytes per cell, row-major: the grey hillshade `g` (default sun)
/// in all three channels, or, with a soil map, `round(g * colour / 255)` per channel, the
/// colour that of the cell's soil (soil_colour); a hole kNodataColour.
/// @param soils null, or a soil map with the grid's number of columns and rows
/// @throws InputError when the soil map's size differs from the grid's
[[nodiscard]] std::vector<std::uint8_t> shaded_rgb(const HeightGrid& grid, const SoilMap* soils);

/// The block size that brings the longer side of `g` to at most `max_side` cells:
/// `ceil(max(columns, rows) / max_side)`, at least 1.
/// @throws InputError for max_side 0
[[nodiscard]] std::size_t downsample_factor(const GridGeometry& g, std::size_t max_side);

/// The grid shrunk by `factor`: each output cell the mean height of a `factor` x `factor`
/// block of cells (the blocks of the last column and row may be partial: the mean of the cells
/// they hold), `ceil(columns / factor)` by `ceil(rows / factor)` cells of `factor` times the
/// size, with the same north-west corner; holes are left out of the mean, and a block of holes
/// is a hole. A factor of 1 returns the grid unchanged.
/// @throws InputError for factor 0
[[nodiscard]] HeightGrid downsample(const HeightGrid& grid, std::size_t factor);

/// The soil map shrunk by `factor` as downsample: each output cell the soil of the block's
/// north-west cell (an index cannot be averaged).
/// @throws InputError for factor 0
[[nodiscard]] SoilMap downsample(const SoilMap& map, std::size_t factor);

}  // namespace terramech
