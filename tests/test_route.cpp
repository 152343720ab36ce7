// The directional cost table and the route planner (docs/routes.md), on analytic surfaces.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "terramech/report/report.hpp"
#include "terramech/route/cost_table.hpp"
#include "terramech/route/route.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/traverse/drive.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

using namespace terramech;

namespace {

const std::string kSource = TERRAMECH_SOURCE_DIR;
constexpr double kDeg = std::numbers::pi / 180.0;

Vehicle curiosity() {
  return load_vehicle_file(kSource + "/vehicles/curiosity.yaml");
}
Soil soil(const std::string& id) {
  return load_soil_file(kSource + "/soils/" + id + ".yaml");
}

CostTableOptions bekker_options() {
  CostTableOptions o;
  o.performance.model = WheelModel::bekker;
  return o;
}

const CostTable& sand_table() {
  static const CostTable t = cost_table(curiosity(), soil("marssim-sand"), bekker_options());
  return t;
}

// A DEM of `columns` x `rows` cells of `cell` metres, lower-left corner at (0, 0), with heights
// z(x, y).
template <class F>
HeightGrid surface(std::size_t columns, std::size_t rows, double cell, F&& z) {
  HeightGrid g;
  g.geometry = {columns, rows, cell, cell, 0.0, static_cast<double>(rows) * cell, {}};
  g.heights.resize(columns * rows);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < columns; ++c)
      g.at(c, r) = z(g.geometry.x(c), g.geometry.y(r));
  return g;
}

SoilMap one_soil(const GridGeometry& g) {
  return {g, std::vector<std::uint16_t>(g.cells(), 0), {"marssim-sand"}};
}

RouteResult plan(const HeightGrid& dem, std::vector<std::array<double, 2>> points,
                 const std::vector<Rock>& rocks = {}, RouteCost cost = RouteCost::energy) {
  const Vehicle v = curiosity();
  const RouteMap map =
      route_map(dem, one_soil(dem.geometry), {sand_table()}, rocks, 0.3, 0.5 * *v.geometry.width);
  return plan_route(dem, map, points, {cost, 16, std::nullopt});
}

}  // namespace

TEST_CASE("pitch and roll on a plane are the traverse's Euler angles") {
  for (const double alpha : {5.0 * kDeg, 20.0 * kDeg, 40.0 * kDeg}) {
    for (const double psi : {0.0, 30.0 * kDeg, 90.0 * kDeg, 135.0 * kDeg, -60.0 * kDeg}) {
      const SlopeAttitude a = attitude_on_slope(alpha, psi);
      // The traverse (drive_phases.cpp, plane_attitude): pitch atan(p), roll atan(q/sqrt(1+p^2))
      // for the plane z = p x + q y in the heading's frame.
      const double p = std::tan(alpha) * std::cos(psi), q = std::tan(alpha) * std::sin(psi);
      CHECK(a.pitch == Approx(std::atan(p)).margin(1e-14));
      CHECK(a.roll == Approx(std::atan(q / std::sqrt(1.0 + p * p))).margin(1e-14));
      // The weight's normal component W cos(pitch) cos(roll) is W cos(alpha).
      CHECK(std::cos(a.pitch) * std::cos(a.roll) == Approx(std::cos(alpha)).epsilon(1e-14));
    }
  }
}

TEST_CASE("the cost table at zero roll is the report's energy per metre and maximum slope") {
  const CostTable& t = sand_table();
  REQUIRE(t.level_ok);
  ReportRequest request;
  request.vehicle = curiosity();
  request.soils = {soil("marssim-sand")};
  request.options.model = WheelModel::bekker;
  request.slopes.clear();
  for (const double tk : t.up_tan)
    request.slopes.push_back(std::atan(tk));
  const Report report = build_report(request);
  CHECK(t.max_pitch == report.soils[0].max_slope.slope);
  REQUIRE(report.cases.size() == t.up_tan.size());
  for (std::size_t k = 0; k < t.up_tan.size(); ++k) {
    const double e = report.cases[k].performance.operating_point.energy_per_metre;
    CHECK(t.energy_per_metre(std::atan(t.up_tan[k])) == Approx(e).epsilon(1e-9));
  }
  const double max = report.soils[0].max_slope.slope;
  CHECK(t.verdict(max * (1.0 - 1e-9), 0.0) == NoGo::go);
  CHECK(t.verdict(max * (1.0 + 1e-9), 0.0) == NoGo::too_steep_up);
}

TEST_CASE("downhill costs less than uphill and is never negative") {
  const CostTable& t = sand_table();
  REQUIRE(t.max_descent > 0.0);
  for (const double tk : t.down_tan) {
    const double down = t.energy_at_tan(-tk), up = t.energy_at_tan(std::min(tk, t.up_tan.back()));
    CHECK(down >= 0.0);
    CHECK(std::isfinite(down));
    if (tk > 0.0 && tk <= t.up_tan.back()) CHECK(down < up);
  }
  CHECK(t.energy_at_tan(-1e-12) == Approx(t.energy_at_tan(0.0)));
  CHECK(t.verdict(-t.max_descent * 1.01, 0.0) == NoGo::too_steep_down);
}

TEST_CASE("a plane steeper than the vehicle climbs is crossed by switchbacks near the optimum") {
  // On the 35 deg plane the geometry of switchbacks alone: the roll limited only by a given
  // 89 deg, not by the side hold (on marssim-sand Curiosity slides across a 35 deg plane at any
  // heading that climbs it; the next cases). The plane 1 deg steeper than it climbs is crossed
  // with the default table, side hold included (its switchbacks roll about 7 deg).
  static const CostTable wide = [] {
    CostTableOptions o = bekker_options();
    o.max_roll = 89.0 * kDeg;
    return cost_table(curiosity(), soil("marssim-sand"), o);
  }();
  const double pmax = sand_table().max_pitch;
  REQUIRE(wide.max_pitch == pmax);
  // 16 moves reach the optimum to 5 % on a plane 1 deg steeper than the vehicle climbs; 32
  // moves (headings 18.4 deg apart at most) on one of 35 deg (docs/routes.md).
  const auto [alpha, connectivity] =
      GENERATE_COPY(table<double, int>({{pmax + 1.0 * kDeg, 16}, {35.0 * kDeg, 32}}));
  INFO("alpha " << alpha / kDeg << " deg, " << connectivity << " moves");
  const CostTable& t = connectivity == 16 ? sand_table() : wide;
  REQUIRE(alpha > pmax);
  const HeightGrid dem =
      surface(60, 100, 0.5, [&](double, double y) { return std::tan(alpha) * y; });
  const RouteMap map = route_map(dem, one_soil(dem.geometry), {t}, {}, 0.3, 1.35);
  const RouteResult r = plan_route(dem, map, {{15.25, 5.25}, {15.25, 45.25}},
                                   {RouteCost::energy, connectivity, std::nullopt});
  REQUIRE(r.status == RouteStatus::found);
  CHECK(r.max_pitch <= pmax);
  for (const RoutePoint& p : r.path)
    CHECK(p.pitch <= pmax);
  // The analytic optimum (Rowe and Ross 1990; models.md section 14): per metre of uphill
  // progress min over psi of E(pitch) / (cos(psi) cos(pitch)), over the permissible headings.
  double best = std::numeric_limits<double>::infinity();
  for (double psi = 0.0; psi < 89.9 * kDeg; psi += 0.001 * kDeg) {
    const SlopeAttitude a = attitude_on_slope(alpha, psi);
    if (t.verdict(a.pitch, a.roll) != NoGo::go) continue;
    best = std::min(best, t.energy_per_metre(a.pitch) / (std::cos(psi) * std::cos(a.pitch)));
  }
  const double optimum = best * 40.0;
  CHECK(r.energy >= optimum * (1.0 - 1e-6));
  CHECK(r.energy <= optimum * 1.05);
  // It zigzags: its horizontal length is well beyond the 40 m straight up, and it turns.
  CHECK(r.length > 1.5 * 40.0);
  int turns = 0;
  for (std::size_t k = 2; k < r.path.size(); ++k)
    if (r.path[k].heading != r.path[k - 1].heading) ++turns;
  CHECK(turns >= 2);
}

TEST_CASE("a wall of rocks is passed through its gap, and without one there is no route") {
  const HeightGrid flat = surface(80, 80, 0.5, [](double, double) { return 0.0; });
  std::vector<Rock> wall, closed;
  for (double y = 0.25; y < 40.0; y += 0.5) {
    const Rock k{20.0, y, 0.6, 0.5};  // taller than the 0.3 m negotiable height
    closed.push_back(k);
    if (y < 26.0 || y > 36.0) wall.push_back(k);
  }
  const RouteResult r = plan(flat, {{5.25, 10.25}, {35.25, 10.25}}, wall);
  REQUIRE(r.status == RouteStatus::found);
  bool through_gap = false;
  for (const RoutePoint& p : r.path)
    if (std::abs(p.x - 20.0) < 0.5 && p.y > 26.0 && p.y < 36.0) through_gap = true;
  CHECK(through_gap);
  const RouteResult none = plan(flat, {{5.25, 10.25}, {35.25, 10.25}}, closed);
  CHECK(none.status == RouteStatus::no_route);
  CHECK_THAT(none.reason, Catch::Contains("enclosed") && Catch::Contains("nearest reachable"));
  REQUIRE(none.nearest);
  CHECK((*none.nearest)[0] < 20.0);
  // The nearest reachable point is the same with an arrival heading asked: the reached cell
  // nearest the goal, at the wall (its rocks, 0.3 m in radius, dilated by the half-width), not
  // the start.
  const Vehicle v = curiosity();
  const RouteMap closed_map = route_map(flat, one_soil(flat.geometry), {sand_table()}, closed, 0.3,
                                        0.5 * *v.geometry.width);
  const RouteResult heading =
      plan_route(flat, closed_map, {{5.25, 10.25}, {35.25, 10.25}}, {RouteCost::energy, 16, 0.0});
  CHECK(heading.status == RouteStatus::no_route);
  REQUIRE(heading.nearest);
  CHECK(*heading.nearest == *none.nearest);
  CHECK((*heading.nearest)[0] > 17.0);
  const RouteResult on_rock = plan(flat, {{5.25, 10.25}, {20.0, 10.25}}, closed);
  CHECK(on_rock.status == RouteStatus::no_route);
  CHECK_THAT(on_rock.reason, Catch::Contains("goal") && Catch::Contains("rock"));
}

TEST_CASE("going up a hill costs more than coming down it") {
  const double h = 2.0, s = 5.0;
  const HeightGrid hill = surface(80, 80, 0.5, [&](double x, double y) {
    return h * std::exp(-((x - 20) * (x - 20) + (y - 20) * (y - 20)) / (2 * s * s));
  });
  const RouteResult up = plan(hill, {{5.25, 20.25}, {20.25, 20.25}});
  const RouteResult down = plan(hill, {{20.25, 20.25}, {5.25, 20.25}});
  REQUIRE(up.status == RouteStatus::found);
  REQUIRE(down.status == RouteStatus::found);
  CHECK(up.energy > down.energy);
  CHECK(up.path.back().cost == Approx(up.total_cost));
}

TEST_CASE("a route goes around a hill when that is cheaper than over it") {
  const double h = 2.0, s = 4.0;
  const HeightGrid hill = surface(80, 80, 0.5, [&](double x, double y) {
    return h * std::exp(-((x - 20) * (x - 20) + (y - 20) * (y - 20)) / (2 * s * s));
  });
  const RouteResult free = plan(hill, {{5.25, 20.25}, {35.25, 20.25}});
  const RouteResult over = plan(hill, {{5.25, 20.25}, {20.25, 20.25}, {35.25, 20.25}});
  REQUIRE(free.status == RouteStatus::found);
  REQUIRE(over.status == RouteStatus::found);
  CHECK(free.energy < over.energy);
  double top = 0.0;
  for (const RoutePoint& p : free.path)
    top = std::max(top, p.z);
  CHECK(top < 0.5 * h);
  // Distance alone goes straight over it.
  const RouteResult shortest = plan(hill, {{5.25, 20.25}, {35.25, 20.25}}, {}, RouteCost::distance);
  CHECK(shortest.length <= free.length);
}

TEST_CASE("a heading at the goal is met by the last move, or said to be impossible") {
  // Issue 31: `--heading-at-goal`. The moves' headings are 26.6 and 18.4 deg apart on square
  // cells with 16 moves (atan(1/2) and 45 deg less it), so the last move comes within half the
  // wider gap, 13.28 deg; with 8 moves, 45 / 2 deg.
  const GridGeometry sq{10, 10, 0.5, 0.5, 0.0, 5.0, {}};
  CHECK(arrival_tolerance(sq, 16) == Approx(0.5 * std::atan(0.5)).epsilon(1e-12));
  CHECK(arrival_tolerance(sq, 8) == Approx(22.5 * kDeg).epsilon(1e-12));
  const Vehicle v = curiosity();
  const HeightGrid flat = surface(80, 60, 0.5, [](double, double) { return 0.0; });
  const RouteMap map =
      route_map(flat, one_soil(flat.geometry), {sand_table()}, {}, 0.3, 0.5 * *v.geometry.width);
  const std::vector<std::array<double, 2>> points{{5.25, 15.25}, {30.25, 15.25}};
  const RouteResult free = plan_route(flat, map, points, {RouteCost::energy, 16, std::nullopt});
  REQUIRE(free.status == RouteStatus::found);
  CHECK(free.path.back().heading == Approx(0.0).margin(1e-12));
  // Arriving heading north (90 deg) on flat ground: the last move is the one due north, and
  // the detour costs more than the straight line, which it cannot take.
  const RouteResult north = plan_route(flat, map, points, {RouteCost::energy, 16, 90.0 * kDeg});
  REQUIRE(north.status == RouteStatus::found);
  CHECK(north.path.back().heading == Approx(90.0 * kDeg).epsilon(1e-12));
  CHECK(north.path.back().x == Approx(30.25).epsilon(1e-12));
  CHECK(north.path.back().y == Approx(15.25).epsilon(1e-12));
  CHECK(north.total_cost > free.total_cost);
  CHECK(north.heading_tolerance == Approx(0.5 * std::atan(0.5)).epsilon(1e-12));
  // Within the tolerance is enough: asking 80 deg also arrives due north.
  const RouteResult near = plan_route(flat, map, points, {RouteCost::energy, 16, 80.0 * kDeg});
  CHECK(near.path.back().heading == Approx(90.0 * kDeg).epsilon(1e-12));
  // Straight up a plane steeper than the vehicle climbs: the goal is reachable by switchbacks
  // but not arriving uphill along the gradient, and the reason says so.
  const CostTable& t = sand_table();
  const double alpha = t.max_pitch + 1.0 * kDeg;
  const HeightGrid steep =
      surface(60, 100, 0.5, [&](double, double y) { return std::tan(alpha) * y; });
  const RouteMap steep_map = route_map(steep, one_soil(steep.geometry), {t}, {}, 0.3, 1.35);
  const RouteResult up = plan_route(steep, steep_map, {{15.25, 5.25}, {15.25, 45.25}},
                                    {RouteCost::energy, 16, 90.0 * kDeg});
  CHECK(up.status == RouteStatus::no_route);
  CHECK_THAT(up.reason,
             Catch::Contains("is reachable, but not along a heading within 13.3 deg of 90 deg"));
}

TEST_CASE("an enclosed goal says what encloses it") {
  // The goal on a mesa whose sides rise at 70 deg: a move onto a side is too steep uphill unless
  // it runs within asin(tan(max pitch) / tan 70) of along the side, and then it rolls past the
  // tip-over angle or still pitches too much. Most of the blocked moves are pitch moves.
  const CostTable& t = sand_table();
  const double k = std::tan(70.0 * kDeg);
  const HeightGrid mesa = surface(80, 80, 0.25, [&](double x, double y) {
    const double r = std::hypot(x - 10.0, y - 10.0);
    return std::clamp(k * (4.0 - r), 0.0, k * 1.0);  // flat top within 3 m, base at 4 m
  });
  const RouteMap map = route_map(mesa, one_soil(mesa.geometry), {t}, {}, 0.3, 1.35);
  const RouteResult r = plan_route(mesa, map, {{3.125, 3.125}, {10.125, 10.125}},
                                   {RouteCost::energy, 16, std::nullopt});
  REQUIRE(r.status == RouteStatus::no_route);
  REQUIRE(r.blocked_by);
  CHECK(*r.blocked_by == NoGo::too_steep_up);
  CHECK_THAT(r.reason, Catch::Contains("no-go moves out of the reachable region are pitch above "
                                       "the maximum climbable slope"));
  CHECK(std::string(no_go_word(*r.blocked_by)) == "too steep");
  // A route that is found has nothing blocking it.
  const RouteResult free = plan_route(mesa, map, {{3.125, 3.125}, {16.125, 3.125}},
                                      {RouteCost::energy, 16, std::nullopt});
  CHECK(free.status == RouteStatus::found);
  CHECK_FALSE(free.blocked_by);
}

TEST_CASE("a start under a rock moves to the nearest go cell within the snap distance") {
  const HeightGrid flat = surface(40, 40, 0.5, [](double, double) { return 0.0; });
  // A 1 m rock 0.5 m tall at (7.25, 7.25), dilated by Curiosity's half-width 1.4 m.
  const std::vector<Rock> rocks{{7.25, 7.25, 1.0, 0.5}};
  const Vehicle v = curiosity();
  const RouteMap map =
      route_map(flat, one_soil(flat.geometry), {sand_table()}, rocks, 0.3, 0.5 * *v.geometry.width);
  const std::vector<std::array<double, 2>> points{{7.25, 7.25}, {14.25, 14.25}};
  const RouteResult stuck = plan_route(flat, map, points, {RouteCost::energy, 16, std::nullopt});
  CHECK(stuck.status == RouteStatus::no_route);
  REQUIRE(stuck.blocked_by);
  CHECK(*stuck.blocked_by == NoGo::rock);
  CHECK_THAT(stuck.reason, Catch::Contains("the start (7.25, 7.25) is in a no-go cell"));
  // Too short a snap leaves it there; 3 m moves it just outside the dilated rock (1.9 m from
  // the rock's centre), to the nearest cell centre beyond it: 2.0 m straight along a row or
  // column (the cells' centres lie on the rock's centre lines).
  RouteOptions o{RouteCost::energy, 16, std::nullopt};
  o.snap = 1.5;
  CHECK(plan_route(flat, map, points, o).status == RouteStatus::no_route);
  o.snap = 3.0;
  const RouteResult moved = plan_route(flat, map, points, o);
  REQUIRE(moved.status == RouteStatus::found);
  REQUIRE(moved.moved.size() == 1);
  CHECK(moved.moved[0].first == "the start");
  const auto [x, y] = moved.moved[0].second;
  CHECK(std::hypot(x - 7.25, y - 7.25) == Approx(2.0).epsilon(1e-12));
  CHECK(moved.path.front().x == x);
  CHECK(moved.path.front().y == y);
  o.snap = -1.0;
  CHECK_THROWS_WITH(plan_route(flat, map, points, o), Catch::Contains("snap"));
}

TEST_CASE("cells within the wheels' reach and a cell of the map's edge are nodata") {
  const HeightGrid flat = surface(40, 40, 0.5, [](double, double) { return 0.0; });
  // Reach 2 m, plus a 0.5 m cell: centres nearer the edge than 2.5 m are nodata.
  const RouteMap map = route_map(flat, one_soil(flat.geometry), {sand_table()}, {}, 0.3, 1.0, 2.0);
  const GridGeometry& g = map.geometry;
  for (std::size_t c = 0; c < g.columns; ++c) {
    const double from_edge = std::min(g.x(c), 20.0 - g.x(c));
    INFO("column " << c << ", centre " << g.x(c) << " m from x = 0");
    CHECK((map.cells[g.index(c, 20)].verdict == NoGo::nodata) == (from_edge < 2.5));
  }
  // Without an edge margin the rock margin serves: 1 m and a cell.
  const RouteMap narrow = route_map(flat, one_soil(flat.geometry), {sand_table()}, {}, 0.3, 1.0);
  CHECK(narrow.cells[g.index(2, 20)].verdict == NoGo::nodata);  // centre 1.25 m in
  CHECK(narrow.cells[g.index(3, 20)].verdict == NoGo::go);      // 1.75 m in
  const RouteResult edge =
      plan_route(flat, map, {{1.25, 10.25}, {10.25, 10.25}}, {RouteCost::energy, 16, std::nullopt});
  CHECK(edge.status == RouteStatus::no_route);
  REQUIRE(edge.blocked_by);
  CHECK(*edge.blocked_by == NoGo::nodata);
}

TEST_CASE("the route's side-slope limit is where the traverse's rover slides across") {
  // Across a uniform side slope (heading along the contours, pitch 0), the table's roll limit
  // on the level is the traverse's side hold at the level operating point's slip. Curiosity on
  // marssim-sand: 2 deg below it the drive holds and arrives, 2 deg above it slides.
  const CostTable& t = sand_table();
  REQUIRE_FALSE(t.up_side_tan.empty());
  const double limit = std::atan(t.roll_limit_tan(0.0));
  INFO("side hold on the level " << limit / kDeg << " deg, tip-over " << t.max_roll / kDeg);
  CHECK(limit < t.max_roll);
  CHECK(limit > 10.0 * kDeg);
  // Uphill the slip grows and the lateral force falls: the limit does not rise.
  for (std::size_t k = 1; k < t.up_tan.size(); ++k)
    CHECK(t.up_side_tan[k] <= t.up_side_tan[k - 1] * (1.0 + 1e-12));
  CHECK(t.verdict(0.0, limit - 0.1 * kDeg) == NoGo::go);
  CHECK(t.verdict(0.0, limit + 0.1 * kDeg) == NoGo::roll);
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  for (const double margin : {-2.0 * kDeg, 2.0 * kDeg}) {
    const double roll = limit + margin;
    INFO("roll " << roll / kDeg << " deg");
    const HeightGrid side =
        surface(200, 120, 0.05, [&](double, double y) { return std::tan(roll) * y; });
    DriveOptions o;
    o.start_x = 3.0;
    o.start_y = 3.0;
    o.heading = 0.0;  // east, along the contours: the left side (north) up
    o.distance = 2.0;
    o.performance.model = WheelModel::bekker;
    const DriveResult r = simulate_drive(v, side, one_soil(side.geometry), {s}, o);
    INFO(r.reason);
    if (margin < 0.0) {
      CHECK(r.status == DriveStatus::arrived);
    } else {
      REQUIRE(r.status == DriveStatus::stuck);
      REQUIRE(r.stop);
      CHECK(r.stop->against == "side slope");
    }
  }
}

TEST_CASE("the planner keeps to the side-hold limit that the table's verdict states") {
  // Along the contours of a plane 1 deg below the side hold on the level the straight route
  // is found; 1 deg above it no point of any route found is beyond the verdict at its pitch.
  const CostTable& t = sand_table();
  const double limit = std::atan(t.roll_limit_tan(0.0));
  for (const double margin : {-1.0 * kDeg, 1.0 * kDeg}) {
    const double alpha = limit + margin;
    INFO("plane " << alpha / kDeg << " deg, limit " << limit / kDeg << " deg");
    const HeightGrid plane =
        surface(60, 60, 0.25, [&](double, double y) { return std::tan(alpha) * y; });
    const RouteMap map = route_map(plane, one_soil(plane.geometry), {t}, {}, 0.3, 1.35);
    const RouteResult r = plan_route(plane, map, {{4.125, 7.625}, {11.125, 7.625}},
                                     {RouteCost::energy, 16, std::nullopt});
    if (margin < 0.0) {
      REQUIRE(r.status == RouteStatus::found);
      CHECK(r.length == Approx(7.0).epsilon(1e-9));
      CHECK(r.max_roll == Approx(alpha).epsilon(1e-4));
    } else {
      if (r.status == RouteStatus::found) CHECK(r.length > 7.5);
      for (const RoutePoint& p : r.path)
        CHECK(t.verdict(p.pitch, p.roll) == NoGo::go);
    }
  }
}
