// Craters (Melosh 1989 after Pike 1974/1977; Trask 1966), rocks (RSVE's lunar counts,
// the Viking and Golombek et al. 2003 laws of models.md section 10), terrain statistics and
// soil-map rules.

#include <catch2/catch.hpp>

#include <boost/math/quadrature/exp_sinh.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "support.hpp"
#include "terramech/error.hpp"
#include "terramech/rocks/mean_free_path.hpp"
#include "terramech/rocks/rock_site.hpp"
#include "terramech/terrain/craters.hpp"
#include "terramech/terrain/feature_csv.hpp"
#include "terramech/terrain/rock_field.hpp"
#include "terramech/terrain/soil_rules.hpp"
#include "terramech/terrain/terrain_stats.hpp"

using namespace terramech;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

HeightGrid flat(std::size_t n, double cell) {
  HeightGrid g;
  g.geometry.columns = g.geometry.rows = n;
  g.geometry.cell_x = g.geometry.cell_y = cell;
  g.geometry.y_max = static_cast<double>(n) * cell;
  g.heights.assign(n * n, 0.0);
  return g;
}

}  // namespace

TEST_CASE("Pike's simple-crater depth and rim height, with D in km") {
  // Melosh (1989): H = 0.196 D^1.01, h_r = 0.036 D^1.01 (km). A 10 m crater: D = 0.01 km.
  CHECK_THAT(crater_depth(10.0), WithinRel(1000.0 * 0.196 * std::pow(0.01, 1.01), 1e-12));
  CHECK_THAT(crater_depth(10.0), WithinRel(1.8718, 1e-4));
  CHECK_THAT(crater_rim_height(10.0), WithinRel(0.34380, 1e-4));
  // A fresh metre-scale crater is about 0.19 D deep (models.md: 0.1-0.2 typical).
  CHECK(crater_depth(2.0) / 2.0 > 0.18);
  CHECK(crater_depth(2.0) / 2.0 < 0.2);
}

TEST_CASE("the crater profile: floor, rim crest, continuous ejecta reaching zero at 2R") {
  const double d = 8.0;
  const double rim = crater_rim_height(d);
  CHECK_THAT(crater_profile(d, 0.0), WithinAbs(rim - crater_depth(d), 1e-12));
  CHECK_THAT(crater_profile(d, 4.0), WithinAbs(rim, 1e-12));
  CHECK_THAT(crater_profile(d, 4.0 + 1e-9), WithinAbs(rim, 1e-8));
  CHECK_THAT(crater_profile(d, 8.0), WithinAbs(0.0, 1e-12));
  CHECK(crater_profile(d, 9.0) == 0.0);
  double previous = rim;
  for (double r = 4.1; r < 8.0; r += 0.1) {
    CHECK(crater_profile(d, r) < previous);  // ejecta thin outward
    previous = crater_profile(d, r);
  }
}

TEST_CASE("crater laws: moon is Trask's equilibrium, sfd is parsed strictly") {
  const CraterLaw moon = parse_crater_law("moon");
  CHECK_THAT(moon.c, WithinRel(std::pow(10.0, -1.1), 1e-12));
  CHECK(moon.b == 2.0);
  const CraterLaw sfd = parse_crater_law("sfd:c=0.05,b=1.8");
  CHECK(sfd.c == 0.05);
  CHECK(sfd.b == 1.8);
  CHECK_THROWS_AS(parse_crater_law("sfd:c=0.05"), InputError);
  CHECK_THROWS_AS(parse_crater_law("sfd:c=0.05,b=1.8,x=1"), InputError);
  CHECK_THROWS_AS(parse_crater_law("sfd:c=-1,b=1.8"), InputError);
  CHECK_THROWS_AS(parse_crater_law("mars"), InputError);
  CHECK_THAT(craters_between(moon, 1.0, 2.0), WithinRel(std::pow(10.0, -1.1) * 0.75, 1e-12));
}

TEST_CASE("drawn craters follow the law within Poisson error") {
  const HeightGrid g = flat(400, 0.5);  // 200 m x 200 m
  const CraterLaw law = lunar_crater_law();
  const auto craters = draw_craters(law, 1.0, 20.0, g.geometry, 5);
  const double area = 200.0 * 200.0;
  const double mean = area * craters_between(law, 1.0, 20.0);
  CHECK(std::abs(static_cast<double>(craters.size()) - mean) < 4.0 * std::sqrt(mean));
  std::size_t large = 0;
  for (const Crater& c : craters) {
    CHECK(c.diameter >= 1.0);
    CHECK(c.diameter < 20.0);
    CHECK(c.x >= 0.0);
    CHECK(c.x < 200.0);
    CHECK(c.y >= 0.0);
    CHECK(c.y < 200.0);
    large += c.diameter >= 2.0 ? 1 : 0;
  }
  const double p = craters_between(law, 2.0, 20.0) / craters_between(law, 1.0, 20.0);
  const auto n = static_cast<double>(craters.size());
  CHECK(std::abs(static_cast<double>(large) - n * p) < 4.0 * std::sqrt(n * p * (1 - p)));
  CHECK(draw_craters(law, 1.0, 20.0, g.geometry, 5).size() == craters.size());
  CHECK_THROWS_AS(draw_craters(law, 2.0, 1.0, g.geometry, 5), InputError);
  CHECK_THROWS_AS(draw_craters(law, 1e-4, 20.0, g.geometry, 5), InputError);  // > 1e7 craters
}

TEST_CASE("a crater on flat ground has its profile, a younger one sits on the older floor") {
  HeightGrid g = flat(201, 0.1);  // centre cell (100, 100) at (10.05, 10.05)
  const double x = 10.05;
  Crater big{x, x, 10.0, crater_depth(10.0), crater_rim_height(10.0)};
  apply_craters(g, {big});
  CHECK_THAT(g.at(100, 100), WithinAbs(crater_profile(10.0, 0.0), 1e-12));
  CHECK_THAT(g.at(130, 100), WithinAbs(crater_profile(10.0, 3.0), 1e-12));
  CHECK_THAT(g.at(180, 100), WithinAbs(crater_profile(10.0, 8.0), 1e-12));
  CHECK(g.at(0, 0) == 0.0);  // beyond 2R
  HeightGrid h = g;
  Crater small{x, x, 1.0, crater_depth(1.0), crater_rim_height(1.0)};
  apply_craters(h, {small});
  // The small crater's pre-impact level is the mean of the big floor under it.
  double level = 0;
  int n = 0;
  for (std::size_t r = 90; r <= 110; ++r)
    for (std::size_t c = 90; c <= 110; ++c) {
      const double dx = g.geometry.x(c) - x, dy = g.geometry.y(r) - x;
      if (dx * dx + dy * dy <= 0.25) {
        level += g.at(c, r);
        ++n;
      }
    }
  level /= n;
  CHECK_THAT(h.at(100, 100), WithinAbs(level + crater_profile(1.0, 0.0), 1e-12));
  CHECK(h.at(130, 100) == g.at(130, 100));  // outside the small crater's ejecta
}

TEST_CASE("the lunar rock law reproduces RSVE's counts per 100 m^2") {
  const RockDistribution lunar = lunar_rock_law();
  const RockHeightLaw h = viking_height_law(2);
  const auto d = [&](double height) { return (height - h.offset) / h.slope; };
  // RSVE: ~100 stones 6-25 cm high, 3-4 of 25-50 cm, 0.6 above 50 cm per 100 m^2.
  CHECK_THAT(100.0 * (cumulative_number(lunar, d(0.06)) - cumulative_number(lunar, d(0.25))),
             WithinRel(100.0, 1e-9));
  CHECK_THAT(100.0 * (cumulative_number(lunar, d(0.25)) - cumulative_number(lunar, d(0.50))),
             WithinRel(3.5, 1e-9));
  CHECK_THAT(100.0 * cumulative_number(lunar, d(0.50)), WithinRel(0.6, 1e-9));
  // The number density integrates to the cumulative number, and the moments are its moments.
  const double d0 = 0.3;
  const auto moment = [&](int k) {
    const auto f = [&](double x) { return std::pow(x, k) * number_density(lunar, x); };
    boost::math::quadrature::exp_sinh<double> tail;
    return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, d0, d(0.5), 12, 1e-13) +
           tail.integrate(f, d(0.5), std::numeric_limits<double>::infinity());
  };
  const RockMoments m = rock_moments(lunar, MfpMode::physical, d0);
  CHECK_THAT(m.m0, WithinRel(moment(0), 1e-6));
  CHECK_THAT(m.m0, WithinRel(cumulative_number(lunar, d0), 1e-6));
  CHECK_THAT(m.m1, WithinRel(moment(1), 1e-6));
  CHECK_THAT(m.m2, WithinRel(moment(2), 1e-6));
  CHECK_THAT(cumulative_area(lunar, d0), WithinRel(0.25 * std::numbers::pi * m.m2, 1e-12));
  const RockSite site = parse_rock_site("lunar");
  CHECK(site.number_law->name == "lunar");
  CHECK(mean_free_path(lunar, MfpMode::physical, 2.0, d0).mean_free_path > 0.0);
}

TEST_CASE("drawn rocks follow their law within Poisson error") {
  const HeightGrid g = flat(200, 0.5);  // 100 m x 100 m
  for (const char* spec : {"vl2", "golombek:k=0.1", "lunar"}) {
    const RockSite site = parse_rock_site(spec);
    const auto rocks = draw_rocks(site, 0.1, 3.0, g.geometry, 9);
    const double mean = 1e4 * rocks_between(site, 0.1, 3.0);
    CHECK(std::abs(static_cast<double>(rocks.size()) - mean) < 4.0 * std::sqrt(mean));
    std::size_t large = 0;
    for (const Rock& r : rocks) {
      CHECK(r.diameter >= 0.1);
      CHECK(r.diameter <= 3.0);
      CHECK_THAT(r.height, WithinRel(site.heights.slope * r.diameter + site.heights.offset, 1e-12));
      large += r.diameter >= 0.3 ? 1 : 0;
    }
    const double p = rocks_between(site, 0.3, 3.0) / rocks_between(site, 0.1, 3.0);
    const auto n = static_cast<double>(rocks.size());
    INFO(spec);
    CHECK(std::abs(static_cast<double>(large) - n * p) < 4.0 * std::sqrt(n * p * (1 - p)));
  }
}

TEST_CASE("a rock on the DEM is a half-spheroid, overlapping rocks keep the taller") {
  HeightGrid g = flat(41, 0.05);  // centre cell (20, 20) at (1.025, 1.025)
  const Rock a{1.025, 1.025, 0.5, 0.2};
  apply_rocks(g, {a});
  CHECK_THAT(g.at(20, 20), WithinAbs(0.2, 1e-6));
  CHECK_THAT(g.at(23, 20), WithinAbs(0.2 * std::sqrt(1.0 - 0.36), 1e-6));  // r = 0.15 m
  CHECK(g.at(26, 20) == 0.0);                                              // r = 0.3 m > 0.25
  HeightGrid h = flat(41, 0.05);
  apply_rocks(h, {a, Rock{1.025, 1.025, 0.3, 0.1}});
  CHECK_THAT(h.at(20, 20), WithinAbs(0.2, 1e-6));
}

TEST_CASE("statistics of planes and ramps are exact") {
  HeightGrid g = flat(64, 0.5);  // 32 m
  const double tilt = std::tan(10.0 * std::numbers::pi / 180.0);
  for (std::size_t r = 0; r < 64; ++r)
    for (std::size_t c = 0; c < 64; ++c)
      g.at(c, r) = 3.0 + tilt * g.geometry.x(c);
  const TerrainStatistics s = terrain_statistics(g);
  CHECK_THAT(s.rms_height, WithinAbs(0.0, 1e-9));
  // Slopes are kept in single precision.
  CHECK_THAT(s.slope_p50, WithinRel(10.0 * std::numbers::pi / 180.0, 1e-6));
  CHECK_THAT(s.slope_max, WithinRel(10.0 * std::numbers::pi / 180.0, 1e-6));
  REQUIRE(s.hurst.has_value());
  CHECK_THAT(*s.hurst, WithinRel(1.0, 1e-9));  // S(L) = (tilt L)^2 along x, 0 along y
  CHECK(s.hurst_missing.empty());
  for (const LagRoughness& r : s.roughness) {
    CHECK_THAT(r.rms_difference, WithinAbs(r.axis == 'x' ? tilt * r.lag : 0.0, 1e-9));
  }
  CHECK_THROWS_AS(terrain_statistics(g, 20.0), InputError);  // baseline longer than 16 m
  CHECK_THROWS_AS(terrain_statistics(flat(3, 1.0)), InputError);
}

TEST_CASE("a grid too small or too flat for the variogram has no Hurst exponent, and says why") {
  // The fit takes lags from two cells to an eighth of the shorter side: 16 cells a side hold
  // only the lag of two cells, 15 none; 24 cells hold two (2 and 3 cells).
  HeightGrid ramp = flat(24, 0.5);
  for (std::size_t r = 0; r < 24; ++r)
    for (std::size_t c = 0; c < 24; ++c)
      ramp.at(c, r) = 0.1 * static_cast<double>(c);
  const TerrainStatistics enough = terrain_statistics(ramp);
  REQUIRE(enough.hurst.has_value());
  CHECK_THAT(*enough.hurst, WithinRel(1.0, 1e-9));  // a ramp: S(L) grows as L^2
  for (const std::size_t n : {std::size_t{4}, std::size_t{15}, std::size_t{16}}) {
    HeightGrid g = flat(n, 0.5);
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t c = 0; c < n; ++c)
        g.at(c, r) = 0.1 * static_cast<double>(c);
    const TerrainStatistics s = terrain_statistics(g);
    INFO(n << " cells a side");
    CHECK_FALSE(s.hurst.has_value());
    CHECK_THAT(s.hurst_missing, Contains(n == 16 ? "only one lag" : "too small"));
  }
  const TerrainStatistics level = terrain_statistics(flat(64, 0.5));
  CHECK_FALSE(level.hurst.has_value());
  CHECK_THAT(level.hurst_missing, Contains("flat"));
}

TEST_CASE("size bins count observed against expected") {
  const std::vector<double> d{1.0, 1.5, 2.0, 3.9, 4.0, 7.0};
  const auto bins = size_bins(d, 1.0, 5.0, [](double lo, double hi) { return hi - lo; });
  REQUIRE(bins.size() == 3);
  CHECK(bins[0].observed == 2);
  CHECK(bins[1].observed == 2);
  CHECK(bins[2].observed == 1);
  CHECK(bins[2].d_max == 5.0);
  CHECK(bins[2].expected == 1.0);
}

TEST_CASE("soil rules: slope, craters and patches, first match wins") {
  test_support::TempDir dir;
  const auto rules_file = dir.write("rules.yaml",
                                    "default: jsc-1a\n"
                                    "rules:\n"
                                    "  - soil: steep\n"
                                    "    slope_above: 15 deg\n"
                                    "  - soil: fines\n"
                                    "    inside_craters: true\n"
                                    "  - soil: rocky\n"
                                    "    patches: {fraction: 25 %, size: 2 m}\n");
  const SoilRules rules = read_soil_rules(rules_file);
  REQUIRE(soils_named(rules) == std::vector<std::string>{"jsc-1a", "steep", "fines", "rocky"});
  // West half flat, east half tilted 20 deg (slopes over 1 m).
  HeightGrid g = flat(80, 0.25);
  const double tilt = std::tan(20.0 * std::numbers::pi / 180.0);
  for (std::size_t r = 0; r < 80; ++r)
    for (std::size_t c = 40; c < 80; ++c)
      g.at(c, r) = tilt * (g.geometry.x(c) - 10.0);
  const Crater crater{5.0, 10.0, 4.0, 0.0, 0.0};  // inside the flat half, radius 2 m
  const SoilMap map = apply_soil_rules(rules, g, {crater}, 3);
  std::size_t steep_east = 0, in_crater = 0, rocky = 0;
  for (std::size_t r = 0; r < 80; ++r) {
    for (std::size_t c = 0; c < 80; ++c) {
      const auto v = map.cells[map.geometry.index(c, r)];
      if (c >= 42) steep_east += v == 1;
      const double dx = g.geometry.x(c) - 5.0, dy = g.geometry.y(r) - 10.0;
      if (dx * dx + dy * dy <= 4.0) in_crater += v == 2;
      rocky += v == 3;
    }
  }
  CHECK(steep_east == 38 * 80);  // every cell a full baseline inside the tilted half
  CHECK(in_crater > 0);
  std::size_t crater_cells = 0;
  for (std::size_t r = 0; r < 80; ++r)
    for (std::size_t c = 0; c < 80; ++c) {
      const double dx = g.geometry.x(c) - 5.0, dy = g.geometry.y(r) - 10.0;
      crater_cells += dx * dx + dy * dy <= 4.0;
    }
  CHECK(in_crater == crater_cells);
  CHECK(rocky > 0);
  CHECK(rocky <= 6400 / 4);
  const SoilMap again = apply_soil_rules(rules, g, {crater}, 3);
  CHECK(again.cells == map.cells);
}

TEST_CASE("soil-map patches cover the fraction asked exactly, or warn with the cover achieved") {
  // Patches asked for 20 % covered 13.9 % where earlier rules had taken part of the field's top
  // fraction, without a word.
  test_support::TempDir dir;
  HeightGrid g = flat(80, 0.25);
  const double tilt = std::tan(20.0 * std::numbers::pi / 180.0);
  for (std::size_t r = 0; r < 80; ++r)
    for (std::size_t c = 40; c < 80; ++c)
      g.at(c, r) = tilt * (g.geometry.x(c) - 10.0);
  const auto count = [](const SoilMap& map, std::uint16_t v) {
    return static_cast<std::size_t>(std::count(map.cells.begin(), map.cells.end(), v));
  };
  const SoilRules some = read_soil_rules(dir.write("some.yaml",
                                                   "default: a\n"
                                                   "rules:\n"
                                                   "  - soil: steep\n"
                                                   "    slope_above: 15 deg\n"
                                                   "  - soil: rocky\n"
                                                   "    patches: {fraction: 20 %, size: 2 m}\n"));
  std::vector<std::string> warnings;
  const SoilMap map = apply_soil_rules(some, g, {}, 3, &warnings);
  CHECK(count(map, 2) == 1280);  // 20 % of 6400 cells, though the slope rule took half
  CHECK(warnings.empty());
  const SoilRules most = read_soil_rules(dir.write("most.yaml",
                                                   "default: a\n"
                                                   "rules:\n"
                                                   "  - soil: steep\n"
                                                   "    slope_above: 15 deg\n"
                                                   "  - soil: rocky\n"
                                                   "    patches: {fraction: 60 %, size: 2 m}\n"));
  const SoilMap full = apply_soil_rules(most, g, {}, 3, &warnings);
  const std::size_t left = count(full, 2);
  CHECK(left + count(full, 1) == 6400);  // every cell the slope rule left
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0],
             Catch::Contains("patches of rocky cover") && Catch::Contains("not the 60 % asked"));
}

TEST_CASE("soil rules are read strictly") {
  test_support::TempDir dir;
  const auto bad = [&](const std::string& text) {
    const auto path = dir.write("bad.yaml", text);
    try {
      (void)read_soil_rules(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string typo = bad("default: a\nrules:\n  - soil: b\n    slope_abve: 10 deg\n");
  INFO(typo);
  CHECK(typo.find("bad.yaml:4") != std::string::npos);
  CHECK(bad("default: a\nrules:\n  - soil: b\n    slope_above: 10\n").find("slope_above") !=
        std::string::npos);
  CHECK(bad("default: a\nrules:\n  - soil: b\n").find("exactly one") != std::string::npos);
  CHECK(bad("default: a\nrules:\n  - soil: b\n    inside_craters: true\n    slope_above: 5 deg\n")
            .find("exactly one") != std::string::npos);
  CHECK(bad("default: a\nrules:\n  - soil: b\n    patches: {fraction: 2, size: 1 m}\n")
            .find("fraction") != std::string::npos);
  CHECK(bad("rules: []\n").find("default") != std::string::npos);
}

TEST_CASE("crater and rock lists round-trip with their provenance") {
  test_support::TempDir dir;
  const std::vector<Crater> craters{{1.5, 2.25, 3.0, crater_depth(3.0), crater_rim_height(3.0)}};
  const auto path = dir.write("c.csv", craters_csv(craters, {"moon", 4096.0, 1.0, 20.0}));
  const CraterList list = read_craters_csv(path);
  CHECK(list.provenance.law == "moon");
  CHECK(list.provenance.area == 4096.0);
  CHECK(list.provenance.d_max == 20.0);
  REQUIRE(list.craters.size() == 1);
  CHECK(list.craters[0].depth == craters[0].depth);
  CHECK(list.craters[0].y == 2.25);
  const auto rocks_path = dir.write("r.csv", rocks_csv({{1, 2, 0.5, 0.261}}, {}));
  CHECK(read_rocks_csv(rocks_path).rocks[0].height == 0.261);
  CHECK(read_rocks_csv(rocks_path).provenance.law.empty());
  const auto bad = dir.write("b.csv", "x [m],y [m],diameter [m],height [m]\n1,2,nan,0.1\n");
  CHECK_THROWS_WITH(read_rocks_csv(bad), Catch::Contains("b.csv:2"));
  const auto wrong = dir.write("w.csv", "x,y,d,h\n");
  CHECK_THROWS_AS(read_rocks_csv(wrong), InputError);
}
