// One verdict from one place (issue "Wheel models that agree with measured wheels", part 4):
// property tests over every shipped vehicle, several soils, slopes 0-30 deg, both wheel models
// and both equilibria, and a regression test for each contradiction the issue lists.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "terramech/models/wong_reece.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/performance/verdict.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

using namespace terramech;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const std::filesystem::path kSource = TERRAMECH_SOURCE_DIR;

Soil soil(const std::string& id) {
  return load_soil_file(kSource / "soils" / (id + ".yaml"));
}

Vehicle vehicle(const std::string& id) {
  return load_vehicle_file(kSource / "vehicles" / (id + ".yaml"));
}

std::vector<Vehicle> shipped_vehicles() {
  std::vector<Vehicle> out;
  for (const auto& e : std::filesystem::directory_iterator(kSource / "vehicles")) {
    if (e.path().extension() == ".yaml") out.push_back(load_vehicle_file(e.path()));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return out;
}

bool has(const std::vector<Status>& s, Status x) {
  return std::find(s.begin(), s.end(), x) != s.end();
}

// A four-wheeler with a wheelbase and CG height, optionally with three axles.
Vehicle loaded_rover(int axles) {
  Vehicle v;
  v.id = "rover";
  v.gravity = gravity::earth;
  v.mass = 1000.0;
  v.wheels = WheelSet{2 * axles, 0.6, 0.25, 2 * axles, {}, axles, {}};
  v.geometry.wheelbase = 2.0;
  v.geometry.cg_height = 0.8;
  return v;
}

}  // namespace

TEST_CASE("verdicts follow from the numbers for every shipped vehicle, soil, slope and model") {
  const std::vector<std::string> soils = {"lunar-regolith", "marssim-sand", "dry-sand-lll",
                                          "snow-us", "loose-sand-wong-reece"};
  for (const Vehicle& v : shipped_vehicles()) {
    for (const auto& id : soils) {
      const SoilModel model = make_soil_model(soil(id), v.gravity);
      for (const WheelModel wm : {WheelModel::bekker, WheelModel::wong_reece}) {
        if (wm == WheelModel::wong_reece && v.locomotion != Locomotion::wheeled) continue;
        for (const Equilibrium eq : {Equilibrium::common, Equilibrium::local}) {
          PerformanceOptions o;
          o.model = wm;
          o.equilibrium = eq;
          const MaxSlope m = max_climbable_slope(v, model, o);
          for (int deg = 0; deg <= 30; deg += 5) {
            o.slope = deg * kDeg;
            const VehiclePerformance p = evaluate_vehicle(v, model, o);
            const auto s = statuses(p);
            INFO(v.id << " on " << id << " at " << deg << " deg, model "
                      << (wm == WheelModel::bekker ? "bekker" : "wong-reece") << ", "
                      << (eq == Equilibrium::common ? "common" : "local") << ", max slope "
                      << m.slope / kDeg << " deg, status " << status_name(status(p)));
            if (p.operating_point.feasible) {
              CHECK(p.operating_point.slip <= o.slip_limit);
              for (const auto& e : p.elements) {
                if (e.driven && e.on_ground) CHECK(e.slip <= o.slip_limit);
              }
              CHECK_FALSE(has(s, Status::cannot_climb));
            } else {
              CHECK(status(p) != Status::ok);
            }
            if (status(p) == Status::ok) {
              CHECK(p.operating_point.feasible);
              CHECK(p.valid);
            }
            CHECK(std::isfinite(p.totals.drawbar_pull));
            // The maximum slope and the verdicts agree, away from the boundary itself. The
            // maximum slope is the top of the feasible range that starts on level ground; a
            // vehicle stuck on level ground has none (a steeper slope, with less normal load,
            // may still carry it: the M113 on U.S. snow sinks to its belly only near level).
            if (o.slope < m.slope - 0.05 * kDeg) CHECK(p.operating_point.feasible);
            if (o.slope > m.slope + 0.05 * kDeg && m.bounded && m.level_ok) {
              CHECK_FALSE(p.operating_point.feasible);
            }
            if (deg == 0) CHECK(p.operating_point.feasible == m.level_ok);
          }
          if (m.level_ok && m.bounded && m.slope > 0.1 * kDeg) {
            o.slope = m.slope - 0.02 * kDeg;
            CHECK(evaluate_vehicle(v, model, o).operating_point.feasible);
            o.slope = m.slope + 0.02 * kDeg;
            CHECK_FALSE(evaluate_vehicle(v, model, o).operating_point.feasible);
          }
        }
      }
    }
  }
}

TEST_CASE("slip over the limit is cannot climb, with the slip a balance would need") {
  // The case: Curiosity on MarsSim sand at 20 deg balanced at slip 0.916 (Bekker with
  // full bulldozing) and was marked ok with the limit at 0.8.
  PerformanceOptions o;
  o.model = WheelModel::bekker;
  o.bulldozing = BulldozingOnset::full;
  o.slope = 20 * kDeg;
  const Vehicle v = vehicle("curiosity");
  const SoilModel model = make_soil_model(soil("marssim-sand"), v.gravity);
  const auto p = evaluate_vehicle(v, model, o);
  CHECK_FALSE(p.operating_point.feasible);
  CHECK(status(p) == Status::cannot_climb);
  REQUIRE(p.operating_point.slip_needed);
  CHECK(*p.operating_point.slip_needed > o.slip_limit);
  CHECK(*p.operating_point.slip_needed < 1.0);
  CHECK(max_climbable_slope(v, model, o).slope < o.slope);
  // A slip limit just above the slip needed makes it an operating point at that slip.
  o.slip_limit = *p.operating_point.slip_needed + 0.01;
  const auto q = evaluate_vehicle(v, model, o);
  CHECK(q.operating_point.feasible);
  CHECK(q.operating_point.slip == Approx(*p.operating_point.slip_needed).epsilon(1e-9));
  for (const auto& w : q.warnings)
    CHECK(w.find("exceeds the slip limit") == std::string::npos);
}

TEST_CASE("a forced slip is not an operating point, and slip 1 has unbounded power") {
  const Vehicle v = vehicle("curiosity");
  const SoilModel model = make_soil_model(soil("marssim-sand"), v.gravity);
  for (const WheelModel wm : {WheelModel::bekker, WheelModel::wong_reece}) {
    PerformanceOptions o;
    o.model = wm;
    o.slip = 0.3;
    const auto p = evaluate_vehicle(v, model, o);
    CHECK(p.operating_point.forced);
    CHECK_FALSE(p.operating_point.feasible);
    CHECK(status(p) == Status::forced_slip);
    CHECK(p.operating_point.net_force == Approx(p.totals.drawbar_pull));
    CHECK(std::abs(p.operating_point.net_force) > 1.0);  // level ground at 0.3: it accelerates
    o.slip = 1.0;
    const auto spin = evaluate_vehicle(v, model, o);
    CHECK(spin.operating_point.power_unbounded);
  }
}

TEST_CASE("a status that cannot climb still says when it is outside validity") {
  // Curiosity on U.S. snow: sinkage/D about 0.3, beyond the closed form, and no balance.
  PerformanceOptions o;
  o.model = WheelModel::bekker;
  o.slope = 20 * kDeg;
  const Vehicle v = vehicle("curiosity");
  const auto p = evaluate_vehicle(v, make_soil_model(soil("snow-us"), v.gravity), o);
  REQUIRE_FALSE(p.valid);
  REQUIRE_FALSE(p.immobilised);
  CHECK_FALSE(p.operating_point.feasible);
  // Both, worst first: before the fix the status said only cannot_climb.
  CHECK(statuses(p) == std::vector<Status>{Status::cannot_climb, Status::outside_validity});
}

TEST_CASE("tracks have a sinkage limit, and a belly on the soil immobilises") {
  // The M113 sinks 0.87 m in U.S. snow against 0.409 m of ground clearance.
  const Vehicle m113 = vehicle("m113");
  const auto p = evaluate_vehicle(m113, make_soil_model(soil("snow-us"), m113.gravity), {});
  CHECK(p.elements.front().sinkage > *m113.geometry.ground_clearance);
  CHECK(p.immobilised);
  CHECK_FALSE(p.valid);
  CHECK(status(p) == Status::immobilised);
  // Without a clearance the plate-size limit still flags a sinkage deeper than the width.
  Vehicle bare = m113;
  bare.geometry.ground_clearance.reset();
  bare.mass = 60000.0;
  const auto q = evaluate_vehicle(bare, make_soil_model(soil("snow-us"), bare.gravity), {});
  CHECK(q.elements.front().sinkage > bare.tracks->width);
  CHECK_FALSE(q.valid);
  CHECK(status(q) != Status::ok);
}

TEST_CASE("a Wong-Reece wheel sunk near its radius is outside validity") {
  const WongReeceSoil s = make_wong_reece_soil(soil("loose-sand-wong-reece"), gravity::earth);
  const auto r = evaluate_wong_reece_wheel(s, 0.3, 0.1, {}, 1000.0, 0.2);  // z about 0.145 m
  REQUIRE_FALSE(r.immobilised);
  CHECK(r.sinkage > 0.25 * 0.3);
  CHECK_FALSE(r.valid());
  const auto shallow = evaluate_wong_reece_wheel(s, 1.2, 0.4, {}, 1000.0, 0.2);
  CHECK(shallow.valid());
}

TEST_CASE("three axles lift off front first and tip over at atan((L/2)/h)") {
  const Vehicle v = loaded_rover(3);
  const SoilModel model = make_soil_model(soil("dry-sand-lll"), v.gravity);
  PerformanceOptions o;
  o.model = WheelModel::bekker;
  o.bulldozing = BulldozingOnset::full;
  const double lift = std::atan(2.0 / (3.0 * 0.8));  // front axle lift-off, L/(3h)
  const double tip = std::atan(1.0 / 0.8);           // tip-over, (L/2)/h
  for (const double slope : {lift - 0.01, lift + 0.01, tip - 0.01}) {
    o.slope = slope;
    const auto p = evaluate_vehicle(v, model, o);
    double sum = 0.0;
    for (const auto& e : p.elements)
      sum += e.normal_load;
    // The loads always carry the weight's normal component, never more.
    CHECK(sum == Approx(v.mass * v.gravity * std::cos(slope)).epsilon(1e-12));
    CHECK_FALSE(p.tipped);
    for (const auto& e : p.elements) {
      CHECK(e.normal_load >= 0.0);
      if (slope > lift && e.axle == 0) CHECK_FALSE(e.on_ground);
      // The first wheel of a rut on the ground bulldozes: the middle axle once the front lifts.
      if (slope > lift && e.axle == 1) {
        CHECK(e.leading);
        CHECK(e.bulldozing_resistance > 0.0);
      }
    }
  }
  o.slope = tip + 0.01;
  const auto p = evaluate_vehicle(v, model, o);
  CHECK(p.tipped);
  CHECK(status(p) == Status::tips_over);
  CHECK_FALSE(p.operating_point.feasible);
  // Two axles tip at the same angle, (L/2)/h.
  const Vehicle two = loaded_rover(2);
  o.slope = tip - 0.01;
  CHECK_FALSE(evaluate_vehicle(two, model, o).tipped);
  o.slope = tip + 0.01;
  CHECK(evaluate_vehicle(two, model, o).tipped);
}

TEST_CASE("the Wong-Reece vehicle finds its best pull below the slip limit") {
  // The case: a 1020 kg four-wheeler with 0.6 m x 0.2 m wheels on loose sand, whose
  // Wong-Reece pull peaks at +143 N per wheel at slip 0.3-0.4 and is -61 N at slip 1. It was
  // reported "cannot climb" on level ground, with a maximum slope of 0.8 deg.
  Vehicle v;
  v.id = "four";
  v.mass = 1020.0;
  v.wheels = WheelSet{4, 0.6, 0.2, 4, {}, 2, {}};
  const Soil sand = soil("loose-sand-wong-reece");
  const SoilModel model = make_soil_model(sand, v.gravity);
  const WongReeceSoil wr = make_wong_reece_soil(sand, v.gravity);
  const double load = 1020.0 * gravity::earth / 4;
  const double peak = evaluate_wong_reece_wheel(wr, 0.6, 0.2, {}, load, 0.35).forces.drawbar_pull;
  CHECK(peak == Approx(143.0).margin(3.0));
  CHECK(evaluate_wong_reece_wheel(wr, 0.6, 0.2, {}, load, 1.0).forces.drawbar_pull < -50.0);
  PerformanceOptions o;
  o.model = WheelModel::wong_reece;
  const auto level = evaluate_vehicle(v, model, o);
  CHECK(level.operating_point.feasible);
  CHECK(level.operating_point.slip < 0.3);
  CHECK(level.totals.max_drawbar_pull >= 4 * peak * (1 - 1e-3));
  const auto m = max_climbable_slope(v, model, o);
  // The pull of four wheels at their peak holds the slope component of the weight: about
  // atan(4 x 143 N / 10 kN), a little more since the normal load falls.
  CHECK(m.slope > 3.0 * kDeg);
  CHECK(m.slope < 3.6 * kDeg);
}

TEST_CASE("Bekker moduli derived for one width warn at another") {
  const Vehicle v = vehicle("curiosity");
  PerformanceOptions o;
  o.model = WheelModel::bekker;
  const auto p = evaluate_vehicle(v, make_soil_model(soil("loose-sand-wong-reece"), v.gravity), o);
  CHECK(std::any_of(p.warnings.begin(), p.warnings.end(), [](const std::string& w) {
    return w.find("equivalent for a width of 0.1524 m only") != std::string::npos;
  }));
}

TEST_CASE("a towed or braked Wong-Reece wheel has no tractive efficiency when it does not pull") {
  const WongReeceSoil s = make_wong_reece_soil(soil("loose-sand-wong-reece"), gravity::earth);
  const auto r = evaluate_wong_reece_wheel(s, 0.6, 0.2, {}, 2500.0, 1.0);
  REQUIRE(r.forces.drawbar_pull < 0.0);
  CHECK_FALSE(r.tractive_efficiency);
}

TEST_CASE("the load-split warning names what is missing") {
  Vehicle v = loaded_rover(2);
  v.geometry.cg_height.reset();
  const auto p = evaluate_vehicle(v, make_soil_model(soil("dry-sand-lll"), v.gravity), {});
  CHECK(std::any_of(p.warnings.begin(), p.warnings.end(), [](const std::string& w) {
    return w.find("gives no cg_height for load transfer") != std::string::npos;
  }));
}
