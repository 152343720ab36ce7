// The hillshade of Horn (1981), "Hill shading and the reflectance map", Proc. IEEE 69(1):
// planes whose grey value follows from I = cos(Z) cos(S) + sin(Z) sin(S) cos(A - aspect),
// the soil colours, and the downsampling for the HTML page.

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <numbers>

#include "terramech/error.hpp"
#include "terramech/terrain/hillshade.hpp"

using namespace terramech;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A `columns` x `rows` grid of `cell_x` by `cell_y` cells with heights z(x, y) at the centres.
HeightGrid plane(std::size_t columns, std::size_t rows, double cell_x, double cell_y,
                 const std::function<double(double, double)>& z) {
  HeightGrid g;
  g.geometry = {columns, rows, cell_x, cell_y, 10.0, 50.0, {}};
  g.heights.resize(columns * rows);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns; ++c)
      g.at(c, r) = z(g.geometry.x(c), g.geometry.y(r));
  }
  return g;
}

// The grey value of the formula for a surface of slope S facing `aspect` (both [rad]) under
// the default sun (azimuth 315 deg, altitude 45 deg).
int expected_grey(double slope, double aspect) {
  const double zenith = (90.0 - 45.0) * kDeg;
  const double lit = std::cos(zenith) * std::cos(slope) +
                     std::sin(zenith) * std::sin(slope) * std::cos(315.0 * kDeg - aspect);
  return static_cast<int>(std::lround(255.0 * std::clamp(lit, 0.0, 1.0)));
}

// Every value of `shade` equals `value`; returns the number that do not (0 on success).
std::size_t count_not(const std::vector<std::uint8_t>& shade, int value) {
  std::size_t bad = 0;
  for (const auto v : shade)
    bad += (static_cast<int>(v) != value) ? 1U : 0U;
  return bad;
}

// As count_not, over the cells not on the raster's border (where the replicated border cell
// halves the gradient across the edge).
std::size_t count_not_inside(const std::vector<std::uint8_t>& shade, const GridGeometry& g,
                             int value) {
  std::size_t bad = 0;
  for (std::size_t r = 1; r + 1 < g.rows; ++r) {
    for (std::size_t c = 1; c + 1 < g.columns; ++c)
      bad += (static_cast<int>(shade[g.index(c, r)]) != value) ? 1U : 0U;
  }
  return bad;
}

}  // namespace

TEST_CASE("a flat plane is lit as cos(zenith) everywhere, edges included") {
  const auto g = plane(7, 5, 0.05, 0.05, [](double, double) { return 3.0; });
  const auto shade = hillshade(g);
  REQUIRE(shade.size() == 35);
  const int want = static_cast<int>(std::lround(255.0 * std::cos(45.0 * kDeg)));
  CHECK(want == 180);
  CHECK(count_not(shade, want) == 0);
}

TEST_CASE("a plane facing the sun at 45 deg is fully lit, facing away, unlit") {
  // Downslope toward the north-west (azimuth 315 deg): z falls along (-1, 1) / sqrt 2.
  const double t = std::tan(45.0 * kDeg);
  const auto towards =
      plane(9, 8, 0.1, 0.1, [&](double x, double y) { return -t * (-x + y) / std::sqrt(2.0); });
  CHECK(expected_grey(45.0 * kDeg, 315.0 * kDeg) == 255);
  CHECK(count_not_inside(hillshade(towards), towards.geometry, 255) == 0);
  // Downslope toward the south-east: cos(45) cos(45) - sin(45) sin(45) = 0.
  const auto away =
      plane(9, 8, 0.1, 0.1, [&](double x, double y) { return t * (-x + y) / std::sqrt(2.0); });
  CHECK(expected_grey(45.0 * kDeg, 135.0 * kDeg) == 0);
  CHECK(count_not_inside(hillshade(away), away.geometry, 0) == 0);
  // Steeper than that, away from the sun, I < 0 is clipped to 0 (the border included).
  const auto steep =
      plane(6, 6, 0.1, 0.1, [&](double x, double y) { return 3.0 * (-x + y) / std::sqrt(2.0); });
  CHECK(count_not(hillshade(steep), 0) == 0);
}

TEST_CASE("a plane facing east at 30 deg has the formula's value, on rectangular cells too") {
  const double t = std::tan(30.0 * kDeg);
  const int want = expected_grey(30.0 * kDeg, 90.0 * kDeg);
  // 255 (cos45 cos30 + sin45 sin30 cos 225deg) = 255 (0.61237 - 0.25) = 92.4
  CHECK(want == 92);
  for (const double cell_y : {0.05, 0.2}) {
    INFO("cell_y " << cell_y);
    const auto g = plane(8, 6, 0.05, cell_y, [&](double x, double) { return -t * x; });
    const auto shade = hillshade(g);
    CHECK(count_not_inside(shade, g.geometry, want) == 0);
    // The northern and southern rows too: z does not change along y.
    for (const std::size_t r : {std::size_t{0}, std::size_t{5}}) {
      for (std::size_t c = 1; c < 7; ++c)
        CHECK(static_cast<int>(shade[g.geometry.index(c, r)]) == want);
    }
    // In the western and eastern columns the replicated border cell halves dz/dx:
    // Horn's difference spans one cell, not two.
    const int edge = expected_grey(std::atan(t / 2.0), 90.0 * kDeg);
    CHECK(edge != want);
    for (std::size_t r = 0; r < 6; ++r) {
      CHECK(static_cast<int>(shade[g.geometry.index(0, r)]) == edge);
      CHECK(static_cast<int>(shade[g.geometry.index(7, r)]) == edge);
    }
  }
  // Facing north at 30 deg: z falls toward the north (growing y).
  const int north = expected_grey(30.0 * kDeg, 0.0);
  const auto n = plane(5, 9, 0.2, 0.05, [&](double, double y) { return t * -y; });
  CHECK(count_not_inside(hillshade(n), n.geometry, north) == 0);
}

TEST_CASE("the sun's azimuth and altitude are parameters") {
  // An east-facing 30 deg plane under a sun in the east at 60 deg altitude: zenith 30 deg,
  // so the sun is along the normal and I = 1.
  const double t = std::tan(30.0 * kDeg);
  const auto g = plane(6, 6, 0.1, 0.1, [&](double x, double) { return -t * x; });
  CHECK(count_not_inside(hillshade(g, 90.0 * kDeg, 60.0 * kDeg), g.geometry, 255) == 0);
  // The sun at the zenith: I = cos(S).
  const int overhead = static_cast<int>(std::lround(255.0 * std::cos(30.0 * kDeg)));
  CHECK(count_not_inside(hillshade(g, 0.0, 90.0 * kDeg), g.geometry, overhead) == 0);
}

TEST_CASE("the border is replicated: a ridge at the edge does not wrap") {
  // A single raised cell in a corner: its own gradient by replication is from its neighbours.
  auto g = plane(4, 4, 1.0, 1.0, [](double, double) { return 0.0; });
  g.at(0, 0) = 1.0;
  const auto shade = hillshade(g);
  // The far corner does not see the bump.
  CHECK(shade[g.geometry.index(3, 3)] == 180);
  // Horn at (0, 0) with replication: a = b = d = e = 1 (the cell itself), others 0:
  // dz/dx = ((c + 2f + i) - (a + 2d + g)) / 8 = (0 - 3) / 8, dz/dy = ((a + 2b + c) - 0) / 8.
  const double dzdx = -3.0 / 8.0, dzdy = 3.0 / 8.0;
  const double slope = std::atan(std::hypot(dzdx, dzdy));
  const double aspect = std::atan2(-dzdx, -dzdy);  // facing south-east
  CHECK(shade[0] == expected_grey(slope, aspect));
}

TEST_CASE("soil colours multiply the hillshade, one Okabe-Ito colour per soil index") {
  const auto g = plane(4, 2, 0.1, 0.1, [](double, double) { return 0.0; });
  SoilMap soils;
  soils.geometry = g.geometry;
  soils.soils = {"a", "b", "c", "d", "e", "f", "g", "h"};
  soils.cells = {0, 1, 2, 3, 4, 5, 6, 7};
  const auto rgb = shaded_rgb(g, &soils);
  REQUIRE(rgb.size() == 24);
  // Okabe & Ito's orange is #E69F00; flat ground is grey 180.
  CHECK(soil_colour(0)[0] == 0xE6);
  CHECK(soil_colour(0)[1] == 0x9F);
  CHECK(soil_colour(0)[2] == 0x00);
  for (std::size_t k = 0; k < 8; ++k) {
    for (std::size_t ch = 0; ch < 3; ++ch) {
      INFO("soil " << k << " channel " << ch);
      CHECK(rgb[3 * k + ch] == std::lround(180.0 * soil_colour(k)[ch] / 255.0));
    }
  }
  CHECK(rgb[0] == 162);  // round(180 * 230 / 255) = round(162.35)
  // The eighth soil repeats the first colour.
  CHECK(rgb[21] == rgb[0]);
  // Without a soil map: grey.
  const auto grey = shaded_rgb(g, nullptr);
  CHECK(count_not(grey, 180) == 0);
  // A soil map of another size is refused.
  soils.geometry.columns = 2;
  soils.geometry.rows = 4;
  CHECK_THROWS_AS(shaded_rgb(g, &soils), InputError);
}

TEST_CASE("downsampling brings the longer side within the bound, averaging blocks") {
  GridGeometry big{8192, 3000, 0.05, 0.05, 0.0, 150.0, {}};
  CHECK(downsample_factor(big, 1024) == 8);
  big.columns = 8193;
  CHECK(downsample_factor(big, 1024) == 9);
  CHECK(downsample_factor(GridGeometry{100, 1025, 1, 1, 0, 0, {}}, 1024) == 2);
  CHECK(downsample_factor(GridGeometry{1024, 1024, 1, 1, 0, 0, {}}, 1024) == 1);
  CHECK(downsample_factor(GridGeometry{3, 2, 1, 1, 0, 0, {}}, 1024) == 1);
  CHECK_THROWS_AS(downsample_factor(big, 0), InputError);
  for (const std::size_t n : {1U, 7U, 1024U, 1025U, 3000U, 4097U}) {
    const GridGeometry g{n, n / 2 + 1, 1, 1, 0, 0, {}};
    const std::size_t k = downsample_factor(g, 1024);
    INFO(n);
    CHECK((g.columns + k - 1) / k <= 1024);
    CHECK((g.rows + k - 1) / k <= 1024);
    if (k > 1) CHECK((g.columns + k - 2) / (k - 1) > 1024);  // and k is the smallest
  }

  // 5 x 3 cells by 2: blocks {0,1}x{0,1}, {2,3}x{0,1}, {4}x{0,1}, then row 2 alone.
  const auto g = plane(5, 3, 0.1, 0.2, [](double x, double y) { return 10.0 * x + y; });
  const HeightGrid d = downsample(g, 2);
  CHECK(d.geometry.columns == 3);
  CHECK(d.geometry.rows == 2);
  CHECK(d.geometry.cell_x == Approx(0.2));
  CHECK(d.geometry.cell_y == Approx(0.4));
  CHECK(d.geometry.x_min == g.geometry.x_min);
  CHECK(d.geometry.y_max == g.geometry.y_max);
  const auto mean = [&](std::vector<std::pair<std::size_t, std::size_t>> cells) {
    double s = 0.0;
    for (const auto& [c, r] : cells)
      s += g.at(c, r);
    return s / static_cast<double>(cells.size());
  };
  CHECK(d.at(0, 0) == Approx(mean({{0, 0}, {1, 0}, {0, 1}, {1, 1}})));
  CHECK(d.at(2, 0) == Approx(mean({{4, 0}, {4, 1}})));
  CHECK(d.at(1, 1) == Approx(mean({{2, 2}, {3, 2}})));
  CHECK(d.at(2, 1) == Approx(g.at(4, 2)));
  CHECK(downsample(g, 1).heights == g.heights);
  CHECK_THROWS_AS(downsample(g, 0), InputError);

  SoilMap soils{g.geometry, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14}, {"s"}};
  const SoilMap ds = downsample(soils, 2);
  CHECK(ds.geometry.columns == 3);
  CHECK(ds.geometry.rows == 2);
  // The north-west cell of each block.
  CHECK(ds.cells == std::vector<std::uint16_t>{0, 2, 4, 10, 12, 14});
}

TEST_CASE("a hole is drawn in the nodata colour, its rim shaded as a plateau, and downsampled") {
  // Issue 32: nodata cells are holes (NaN), drawn in one colour no relief or soil has.
  HeightGrid g = plane(6, 4, 1.0, 1.0, [](double, double) { return 2.0; });
  g.at(2, 1) = std::nan("");
  const std::vector<std::uint8_t> grey = hillshade(g);
  const int flat = expected_grey(0.0, 0.0);
  CHECK(grey[g.geometry.index(2, 1)] == 0);
  for (std::size_t k = 0; k < grey.size(); ++k)  // every other cell, the rim too, is flat
    if (k != g.geometry.index(2, 1)) CHECK(static_cast<int>(grey[k]) == flat);
  const std::vector<std::uint8_t> rgb = shaded_rgb(g, nullptr);
  const std::size_t k = g.geometry.index(2, 1);
  CHECK(std::vector<std::uint8_t>(rgb.begin() + static_cast<long>(3 * k),
                                  rgb.begin() + static_cast<long>(3 * k + 3)) ==
        std::vector<std::uint8_t>{kNodataColour[0], kNodataColour[1], kNodataColour[2]});
  for (const auto& colour : kSoilPalette)
    CHECK(colour != kNodataColour);
  // A 2 x 2 block with one hole is the mean of the other three; a block of holes is a hole.
  g.at(3, 0) = 5.0;
  g.at(4, 2) = g.at(5, 2) = g.at(4, 3) = g.at(5, 3) = std::nan("");
  const HeightGrid d = downsample(g, 2);
  CHECK(d.at(1, 0) == Approx((2.0 + 5.0 + 2.0) / 3.0).epsilon(1e-15));
  CHECK(std::isnan(d.at(2, 1)));
  CHECK(d.at(0, 0) == 2.0);
}
