// The pictures' shared parts: the palette (viridis against matplotlib's published colours, one
// copy for the maps and the 3-D view) and the plots' layout (legend outside the data, the
// figure grown to hold it, the y axis's title clear of its tick labels).
#include <catch2/catch.hpp>

#include <regex>
#include <string>

#include "support.hpp"
#include "terramech/io/html_page.hpp"
#include "terramech/io/palette.hpp"
#include "terramech/io/scene_view.hpp"
#include "terramech/io/svg_plot.hpp"
#include "terramech/terrain/traversability_document.hpp"

using namespace terramech;
using test_support::count;

namespace {

// The numeric value of attribute `name` of the first element matching `element` in `svg`.
double attribute(const std::string& svg, const std::string& element, const std::string& name) {
  std::smatch m;
  const std::regex re("<" + element + "[^>]*\\s" + name + "=\"([-0-9.e]+)\"");
  REQUIRE(std::regex_search(svg, m, re));
  return std::stod(m[1].str());
}

io::PlotSpec spec_with(std::size_t series, const std::string& name) {
  io::PlotSpec p{"A plot", "x [m]", "y [N]", {}};
  for (std::size_t k = 0; k < series; ++k) {
    io::PlotSeries s{name + " " + std::to_string(k), {}};
    for (int i = 0; i <= 10; ++i)
      s.points.push_back({0.1 * i, static_cast<double>(k) + 0.01 * i * i, true});
    p.series.push_back(std::move(s));
  }
  return p;
}

}  // namespace

TEST_CASE("viridis is matplotlib's at its ends and middle, and the maps draw it") {
  // matplotlib's viridis (van der Walt and Smith 2015) at 0, 0.25, 0.5, 0.75 and 1: #440154,
  // #3B528B, #21918C, #5EC962 and #FDE725.
  using Rgb = std::array<std::uint8_t, 3>;
  CHECK(io::viridis(0.0) == Rgb{0x44, 0x01, 0x54});
  CHECK(io::viridis(0.25) == Rgb{0x3B, 0x52, 0x8B});
  CHECK(io::viridis(0.5) == Rgb{0x21, 0x91, 0x8C});
  CHECK(io::viridis(0.75) == Rgb{0x5E, 0xC9, 0x62});
  CHECK(io::viridis(1.0) == Rgb{0xFD, 0xE7, 0x25});
  CHECK(io::viridis(-3.0) == io::viridis(0.0));
  CHECK(io::viridis(7.0) == io::viridis(1.0));
  CHECK(io::viridis(std::nan("")) == io::viridis(0.5));
  // Linear between stops: a quarter of the way from the first to the second.
  const Rgb q = io::viridis(0.0625);
  CHECK(q[2] ==
        static_cast<std::uint8_t>(std::lround(255.0 * (0.329415 + 0.25 * (0.545706 - 0.329415)))));
  for (const double u : {0.0, 0.1, 0.33, 0.5, 0.8, 1.0})
    CHECK(cost_colour(u) == io::viridis(u));
}

TEST_CASE("the 3-D view's script draws the palette's viridis stops, not a copy of its own") {
  io::Scene scene;
  scene.terrain.columns = 2;
  scene.terrain.rows = 2;
  scene.terrain.cell_x = scene.terrain.cell_y = 1.0;
  scene.terrain.heights.assign(4, 0.0F);
  scene.terrain.rgb.assign(12, 128);
  const std::string page = io::scene_view_html(scene);
  CHECK(count(page,
              "scale:[[0.267004,0.004874,0.329415],[0.229739,0.322361,0.545706],"
              "[0.127568,0.566949,0.550556],[0.369214,0.788888,0.382914],"
              "[0.993248,0.906157,0.143936]]") == 1);
  CHECK(count(page, "0.229, 0.322") == 0);  // the stops the script had written in itself
}

TEST_CASE("a plot's legend stands right of the frame and the figure grows to hold it") {
  for (const std::size_t n : {1U, 5U, 30U}) {
    INFO(n << " series");
    const std::string svg = io::svg_plot(spec_with(n, "a soil with a long name, wrapped"));
    const double frame_x = attribute(svg, "rect class=\"frame\"", "x");
    const double frame_w = attribute(svg, "rect class=\"frame\"", "width");
    const double frame_y = attribute(svg, "rect class=\"frame\"", "y");
    const double frame_h = attribute(svg, "rect class=\"frame\"", "height");
    const double width = attribute(svg, "svg", "width");
    const double height = attribute(svg, "svg", "height");
    CHECK(count(svg, "class=\"legend\"") == n);
    // Every entry's text starts right of the frame, and the last one's second line fits.
    std::smatch m;
    std::string rest = svg;
    const std::regex legend("<text class=\"legend\" x=\"([-0-9.e]+)\" y=\"([-0-9.e]+)\"");
    double last_y = 0.0;
    while (std::regex_search(rest, m, legend)) {
      CHECK(std::stod(m[1].str()) > frame_x + frame_w);
      last_y = std::stod(m[2].str());
      rest = m.suffix();
    }
    CHECK(last_y + 14.0 < height);
    CHECK(width > frame_x + frame_w + 24 * 6.0);
    CHECK(height >= frame_y + frame_h);
  }
  // 30 entries of two lines each need 30 x 32 px: more than the 300 px frame.
  CHECK(attribute(io::svg_plot(spec_with(30, "a soil with a long name, wrapped")), "svg",
                  "height") > 30 * 32);
}

TEST_CASE("a plot titled by its one series has no legend and keeps its frame") {
  io::PlotSpec p = spec_with(1, "speed");
  p.legend = false;
  const std::string svg = io::svg_plot(p);
  CHECK(count(svg, "class=\"legend\"") == 0);
  CHECK(count(svg, "data-series=\"speed 0\"") == 1);
  CHECK(attribute(svg, "svg", "width") == 640.0);
  CHECK(attribute(svg, "svg", "height") == 400.0);
}

TEST_CASE("the y axis's title stands left of the widest tick label") {
  // Ticks such as 0.100015 (a steady speed's axis) are 8 characters: the margin widens so that
  // the title, about 12 px tall when rotated, clears them at 7.2 px a character.
  io::PlotSpec p{"Speed", "time [s]", "ground speed [m/s]", {}};
  io::PlotSeries s{"speed", {}};
  for (int i = 0; i <= 10; ++i)
    s.points.push_back({static_cast<double>(i), 0.10001 + 0.000005 * i, true});
  p.series.push_back(s);
  const std::string svg = io::svg_plot(p);
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, std::regex(">(0\\.1000[0-9]+)</text>")));
  const std::size_t characters = m[1].str().size();
  const double frame_x = attribute(svg, "rect class=\"frame\"", "x");
  REQUIRE(std::regex_search(svg, m, std::regex("transform=\"translate\\(([-0-9.e]+),")));
  const double title_x = std::stod(m[1].str());
  CHECK(title_x + 6.0 < frame_x - 6.0 - 7.2 * static_cast<double>(characters));
  CHECK(title_x >= 14.0);
}

TEST_CASE("marked points are open circles in their series' colour") {
  io::PlotSpec p = spec_with(2, "slip");
  p.series[1].marks = {{0.0, 1.0, true}, {0.5, 1.25, true}, {1.0, 2.0, true}, {0.2, 0.0, false}};
  const std::string svg = io::svg_plot(p);
  CHECK(count(svg, "class=\"mark\"") == 3);
  CHECK(count(svg, "fill=\"white\" stroke=\"" + std::string(io::kSeriesColours[1]) + "\"") == 3);
}
