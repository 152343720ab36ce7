// Drive motors (issue 31, item 3): a wheel's motor gives at most its torque-speed envelope
// (docs/models.md, "Motor limits"); the report's operating point and maximum slope and the
// traverse's steps hold every driven wheel to it, and a drive that needs more stops "stuck"
// against "motor torque".
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "drive_fixtures.hpp"
#include "support.hpp"
#include "terramech/error.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/traverse/drive.hpp"
#include "terramech/vehicle/motor.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

using namespace terramech;
using Catch::Matchers::Contains;
using test_fixtures::dem;
using test_fixtures::one_soil;

namespace {

const std::string kSource = TERRAMECH_SOURCE_DIR;
constexpr double kDeg = std::numbers::pi / 180.0;

Vehicle curiosity() {
  return load_vehicle_file(kSource + "/vehicles/curiosity.yaml");
}
Soil sand() {
  return load_soil_file(kSource + "/soils/marssim-sand.yaml");
}

}  // namespace

TEST_CASE("the motor envelope is the stall torque, the DC motor's line and the power limit") {
  // By hand: T_s = 100 N m, w_0 = 2 rad/s gives 100 (1 - w/2): 50 N m at 1 rad/s, 0 at and past
  // 2 rad/s; a 30 W limit caps it at 30 / w: 30 N m at 1 rad/s, while at 0.1 rad/s the line's
  // 95 N m is below 300 N m.
  MotorEnvelope m{100.0, std::nullopt, 2.0};
  CHECK(motor_torque_limit(m, 0.0) == Approx(100.0).epsilon(1e-15));
  CHECK(motor_torque_limit(m, 1.0) == Approx(50.0).epsilon(1e-15));
  CHECK(motor_torque_limit(m, -1.0) == Approx(50.0).epsilon(1e-15));
  CHECK(motor_torque_limit(m, 2.0) == 0.0);
  CHECK(motor_torque_limit(m, 5.0) == 0.0);
  m.max_power = 30.0;
  CHECK(motor_torque_limit(m, 1.0) == Approx(30.0).epsilon(1e-15));
  CHECK(motor_torque_limit(m, 0.1) == Approx(95.0).epsilon(1e-15));
  CHECK(motor_torque_limit(m, 0.0) == Approx(100.0).epsilon(1e-15));
  // Power limit only: the stall torque below w = P / T_s, then P / w.
  const MotorEnvelope p{100.0, 30.0, std::nullopt};
  CHECK(motor_torque_limit(p, 0.2) == Approx(100.0).epsilon(1e-15));
  CHECK(motor_torque_limit(p, 3.0) == Approx(10.0).epsilon(1e-15));
  // Property: never negative, never above the stall torque, never rising with speed.
  double last = m.stall_torque;
  for (double w = 0.0; w <= 3.0; w += 0.01) {
    const double t = motor_torque_limit(m, w);
    CHECK(t >= 0.0);
    CHECK(t <= last);
    last = t;
  }
}

TEST_CASE("a vehicle file's wheels.motor is read with its units, and bad ones are refused") {
  const std::string base = test_support::slurp(kSource + "/vehicles/curiosity.yaml");
  const auto with = [&](const std::string& motor) {
    std::string text = base;
    const auto at = text.find("  per_rut: 3\n");
    REQUIRE(at != std::string::npos);
    text.insert(at, "  motor: " + motor + "\n");
    // Curiosity's file has a provenance section, so each number added needs its entry.
    for (const std::string key : {"stall_torque", "max_power", "no_load_speed"}) {
      if (motor.find(key + ":") == std::string::npos) continue;
      text.insert(text.find("provenance:\n") + 12,
                  "  wheels.motor." + key + ": {assumed: a test}\n");
    }
    return text;
  };
  const Vehicle v =
      parse_vehicle(with("{stall_torque: 0.2 kN m, max_power: 60 W, no_load_speed: 30 rpm}"),
                    "curiosity.yaml", "curiosity");
  REQUIRE(v.wheels->motor);
  CHECK(v.wheels->motor->stall_torque == Approx(200.0).epsilon(1e-15));
  CHECK(*v.wheels->motor->max_power == Approx(60.0).epsilon(1e-15));
  CHECK(*v.wheels->motor->no_load_speed == Approx(std::numbers::pi).epsilon(1e-15));
  CHECK_FALSE(curiosity().wheels->motor);
  const auto error = [&](const std::string& motor) {
    try {
      (void)parse_vehicle(with(motor), "curiosity.yaml", "curiosity");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error("{max_power: 60 W}"), Contains("wheels.motor.stall_torque"));
  CHECK_THAT(error("{stall_torque: 200}"),
             Contains("wheels.motor.stall_torque") && Contains("unit"));
  CHECK_THAT(error("{stall_torque: 200 N m, no_load_speed: 3 m/s}"),
             Contains("wheels.motor.no_load_speed"));
  CHECK_THAT(error("{stall_torque: -5 N m}"), Contains("a torque from 1 mN m to 10 MN m"));
  CHECK_THAT(error("{stall_torque: 200 N m, max_power: 0 W}"), Contains("wheels.motor.max_power"));
  CHECK_THAT(error("{stall_torque: 200 N m, gear: 3}"), Contains("wheels.motor.gear: unknown key"));
}

TEST_CASE("a motor bounds the climb: the report and the drive stop at the slope it sets") {
  // The torque the soil needs rises with the slope, so a stall torque equal to the largest
  // driven-wheel torque of the report at 12 deg makes 12 deg the maximum slope, and a motor
  // line through that wheel's torque at its speed does the same. Curiosity on MarsSim sand,
  // whose soil alone allows more than 20 deg (local equilibrium, both wheel models).
  const Soil s = sand();
  const double theta = 12.0 * kDeg;
  for (const WheelModel model : {WheelModel::bekker, WheelModel::wong_reece}) {
    INFO(wheel_model_name(model));
    Vehicle v = curiosity();
    PerformanceOptions p;
    p.model = model;
    p.equilibrium = Equilibrium::local;
    p.speed = 0.05;
    const SoilModel sm = make_soil_model(s, v.gravity);
    REQUIRE(max_climbable_slope(v, sm, p).slope > 20.0 * kDeg);
    p.slope = theta;
    const VehiclePerformance free = evaluate_vehicle(v, sm, p);
    REQUIRE(free.operating_point.feasible);
    const double needed = *free.operating_point.torque_per_driven_wheel;

    v.wheels->motor = MotorEnvelope{needed, std::nullopt, std::nullopt};
    CHECK(max_climbable_slope(v, sm, p).slope == Approx(theta).epsilon(1e-6));
    p.slope = theta + 0.5 * kDeg;
    const VehiclePerformance over = evaluate_vehicle(v, sm, p);
    CHECK_FALSE(over.operating_point.feasible);
    CHECK(over.operating_point.motor_limited);
    CHECK(over.operating_point.margin < 0.0);
    CHECK_THAT(over.operating_point.reason, Contains("motor torque: wheel axle"));
    p.slope = theta - 0.5 * kDeg;
    const VehiclePerformance under = evaluate_vehicle(v, sm, p);
    CHECK(under.operating_point.feasible);
    for (const ElementResult& e : under.elements) {
      if (!e.driven) continue;
      REQUIRE(e.motor_torque);
      CHECK(*e.motor_torque == needed);
      CHECK(e.torque < needed);
    }

    // The line T_s (1 - w / w_0) with T_s twice that torque, through the tightest wheel's torque
    // at its speed at 12 deg: w_0 = w_k / (1 - T_k / T_s), the largest over the wheels.
    double w0 = 0.0;
    for (const ElementResult& e : free.elements) {
      if (e.driven) w0 = std::max(w0, e.angular_speed / (1.0 - e.torque / (2.0 * needed)));
    }
    v.wheels->motor = MotorEnvelope{2.0 * needed, std::nullopt, w0};
    p.slope = 0.0;
    CHECK(max_climbable_slope(v, sm, p).slope == Approx(theta).epsilon(1e-6));
    // Faster, the line gives less: the maximum slope falls.
    p.speed = 0.06;
    CHECK(max_climbable_slope(v, sm, p).slope < theta - 0.5 * kDeg);
    p.speed = 0.05;

    // The drive on the same slopes, with the stall torque alone: it climbs 11.5 deg, and on
    // 12.5 deg it is stuck where it starts, against its motors.
    v.wheels->motor = MotorEnvelope{needed, std::nullopt, std::nullopt};
    const auto drive_at = [&](double slope) {
      const HeightGrid g =
          dem(300, 200, 0.05, [&](double x, double) { return std::tan(slope) * x; });
      DriveOptions o;
      o.start_x = 5.0;
      o.start_y = 5.0;
      o.distance = 0.5;
      o.performance = p;
      return simulate_drive(v, g, one_soil(g, s), {s}, o);
    };
    const DriveResult climbs = drive_at(theta - 0.5 * kDeg);
    CHECK(climbs.status == DriveStatus::arrived);
    for (const DriveStep& st : climbs.steps) {
      for (const DriveWheel& w : st.wheels) {
        if (!w.driven) continue;
        REQUIRE(w.motor_torque);
        CHECK(w.torque <= *w.motor_torque);
      }
    }
    const DriveResult stuck = drive_at(theta + 0.5 * kDeg);
    REQUIRE(stuck.status == DriveStatus::stuck);
    REQUIRE(stuck.stop);
    CHECK(stuck.stop->against == "motor torque");
    CHECK(stuck.stop->x == Approx(5.0).margin(1e-9));
    CHECK_THAT(stuck.stop->wheel, Contains("wheel axle"));
    CHECK_THAT(stuck.reason, Contains("motor torque: the wheel needs"));
    CHECK(drive_exit_status(stuck.status) == 4);
  }
}

TEST_CASE("a drive from flat ground onto a ramp its motors cannot climb stops at the ramp") {
  // Flat to x = 6 m, then 16 deg; Curiosity starts at x = 3 m with a stall torque that 16 deg
  // needs more than (the report's torque at 14 deg). It drives over the flat and stops when
  // its wheels meet the ramp, each earlier step within the motors.
  const Soil s = sand();
  Vehicle v = curiosity();
  PerformanceOptions p;
  p.model = WheelModel::bekker;
  p.equilibrium = Equilibrium::local;
  p.speed = 0.05;
  p.slope = 14.0 * kDeg;
  const double stall = *evaluate_vehicle(v, s, p).operating_point.torque_per_driven_wheel;
  v.wheels->motor = MotorEnvelope{stall, std::nullopt, std::nullopt};
  const double ramp = std::tan(16.0 * kDeg);
  const HeightGrid g =
      dem(300, 200, 0.05, [&](double x, double) { return x < 6.0 ? 0.0 : ramp * (x - 6.0); });
  DriveOptions o;
  o.start_x = 3.0;
  o.start_y = 5.0;
  o.distance = 6.0;
  o.performance = p;
  const DriveResult r = simulate_drive(v, g, one_soil(g, s), {s}, o);
  REQUIRE(r.status == DriveStatus::stuck);
  REQUIRE(r.stop);
  CHECK(r.stop->against == "motor torque");
  // The front wheel (1.1 m ahead of the reference, radius 0.25 m) touches the ramp.
  CHECK(r.stop->x + 1.1 + 0.25 > 6.0);
  CHECK(r.stop->x < 6.0 + 1.1);
  CHECK(r.distance > 1.5);
  for (const DriveStep& st : r.steps) {
    for (const DriveWheel& w : st.wheels) {
      if (w.driven && w.motor_torque) CHECK(w.torque <= *w.motor_torque);
    }
  }
}

TEST_CASE("optimal traction never needs more power than local or common on the same step") {
  // Issue 31's property: on the same step (the same pose: no side slope, so every policy moves
  // the body alike) the optimal slips need no more power than the local or the common ones.
  // Curiosity over a wavy 8 deg climb with its left wheels on MarsSim sand and its right on
  // lunar regolith, so the wheels' thrust-slip curves differ and sharing the pull by load
  // (local) or at one slip (common) is not the least power.
  const Vehicle v = curiosity();
  const Soil left = sand();
  const Soil right = load_soil_file(kSource + "/soils/lunar-regolith.yaml");
  const HeightGrid g = dem(240, 100, 0.05, [](double x, double) {
    return 0.1 * std::sin(2.0 * x) + std::tan(8.0 * kDeg) * x;
  });
  SoilMap map = one_soil(g, left);
  map.soils = {left.id, right.id};
  for (std::size_t r = 0; r < g.geometry.rows; ++r)
    for (std::size_t c = 0; c < g.geometry.columns; ++c)
      map.cells[g.geometry.index(c, r)] = g.geometry.y(r) < 2.5 ? 1 : 0;
  for (const WheelModel model : {WheelModel::bekker, WheelModel::wong_reece}) {
    INFO(wheel_model_name(model));
    const auto run_vehicle = [&](const Vehicle& vehicle, Equilibrium e, bool optimal) {
      DriveOptions o;
      o.start_x = 3.0;
      o.start_y = 2.5;
      o.distance = 6.0;
      o.performance.model = model;
      o.performance.speed = 0.05;
      o.performance.equilibrium = e;
      o.optimal_traction = optimal;
      return simulate_drive(vehicle, g, map, {left, right}, o);
    };
    const auto run = [&](Equilibrium e, bool optimal) { return run_vehicle(v, e, optimal); };
    const DriveResult local = run(Equilibrium::local, false);
    const DriveResult common = run(Equilibrium::common, false);
    const DriveResult best = run(Equilibrium::local, true);
    REQUIRE(local.status == DriveStatus::arrived);
    REQUIRE(common.status == DriveStatus::arrived);
    REQUIRE(best.status == DriveStatus::arrived);
    REQUIRE(best.steps.size() == local.steps.size());
    REQUIRE(best.steps.size() == common.steps.size());
    for (std::size_t k = 0; k < best.steps.size(); ++k) {
      const DriveStep& b = best.steps[k];
      REQUIRE(b.x == Approx(local.steps[k].x).margin(1e-9));
      CHECK(b.power <= local.steps[k].power * (1.0 + 1e-12));
      CHECK(b.power <= common.steps[k].power * (1.0 + 1e-12));
    }
    INFO("energy: local " << local.energy << " J, common " << common.energy << " J, optimal "
                          << best.energy << " J");
    // Measured: the optimum is close to the common slip (Bekker 0.002 %, Wong-Reece 0.25 %
    // below it) and well below local equilibrium's (22 % and 10 %), which shares the pull by
    // load whatever each wheel's soil.
    CHECK(best.energy < common.energy);
    CHECK(best.energy < 0.95 * local.energy);
    // Motors just below the common answer's largest torque (local's is larger): both are stuck
    // against them, optimal traction moves the torque to the wheels with room and arrives.
    double peak = 0.0;
    for (const double t : common.max_torque)
      peak = std::max(peak, t);
    Vehicle limited = v;
    limited.wheels->motor = MotorEnvelope{0.97 * peak, std::nullopt, std::nullopt};
    const auto run_limited = [&](Equilibrium e, bool optimal) {
      return run_vehicle(limited, e, optimal);
    };
    CHECK(run_limited(Equilibrium::common, false).status == DriveStatus::stuck);
    CHECK(run_limited(Equilibrium::local, false).status == DriveStatus::stuck);
    const DriveResult held = run_limited(Equilibrium::local, true);
    INFO(held.reason);
    CHECK(held.status == DriveStatus::arrived);
    // Motors at half that torque: no slips balance within them, and the optimal drive says
    // so as the others do, against "motor torque" with the wheel named.
    limited.wheels->motor->stall_torque = 0.5 * peak;
    const DriveResult weak = run_limited(Equilibrium::local, true);
    REQUIRE(weak.status == DriveStatus::stuck);
    REQUIRE(weak.stop);
    CHECK(weak.stop->against == "motor torque");
    CHECK_THAT(weak.stop->wheel, Contains("wheel axle"));
  }
}

TEST_CASE("optimal traction in a skid turn carries the couple at no more power than local") {
  // Issue 31's property in a skid turn (docs/traverse.md, "Traction"): local equilibrium is the
  // only policy that carries the turning couple (a common slip carries none), so optimal
  // traction is held to it, each side pulling what local equilibrium has that side pull. Level
  // ground, so every policy moves the body alike; Curiosity's wheels on stripes of MarsSim sand
  // and lunar regolith 1 m wide across its path, so that the wheels of a side stand on
  // different soils and sharing a side's pull by load is not the least power.
  const Vehicle v = curiosity();
  const Soil sand_soil = sand();
  const Soil regolith = load_soil_file(kSource + "/soils/lunar-regolith.yaml");
  const HeightGrid g = dem(300, 300, 0.05, [](double, double) { return 0.0; });
  SoilMap map = one_soil(g, sand_soil);
  map.soils = {sand_soil.id, regolith.id};
  for (std::size_t r = 0; r < g.geometry.rows; ++r)
    for (std::size_t c = 0; c < g.geometry.columns; ++c)
      map.cells[g.geometry.index(c, r)] =
          static_cast<int>(std::floor(g.geometry.x(c))) % 2 == 0 ? 0 : 1;
  for (const WheelModel model : {WheelModel::wong_reece, WheelModel::bekker}) {
    INFO(wheel_model_name(model));
    const auto run = [&](bool optimal) {
      DriveOptions o;
      o.start_x = 7.5;
      o.start_y = 7.5;
      o.duration = 4.0;
      o.performance.model = model;
      o.performance.speed = 0.05;
      o.performance.equilibrium = Equilibrium::local;
      o.skid_difference = 0.02;
      o.optimal_traction = optimal;
      return simulate_drive(v, g, map, {sand_soil, regolith}, o);
    };
    const DriveResult local = run(false);
    const DriveResult best = run(true);
    REQUIRE(local.status == DriveStatus::arrived);
    REQUIRE(best.status == DriveStatus::arrived);
    REQUIRE(best.steps.size() == local.steps.size());
    double gained = 0.0;
    for (std::size_t k = 0; k < best.steps.size(); ++k) {
      const DriveStep& b = best.steps[k];
      const DriveStep& l = local.steps[k];
      REQUIRE(b.x == Approx(l.x).margin(1e-9));
      REQUIRE(b.yaw == Approx(l.yaw).margin(1e-12));
      REQUIRE(b.scrub_moment > 0.0);
      CHECK(b.power <= l.power * (1.0 + 1e-12));
      gained = std::max(gained, 1.0 - b.power / l.power);
      // Each side pulls what local equilibrium has it pull: the couple of the pulls about the
      // centre line is local's.
      double couple_b = 0.0, couple_l = 0.0;
      for (std::size_t w = 0; w < b.wheels.size(); ++w) {
        const double by =
            -(b.wheels[w].x - b.x) * std::sin(b.yaw) + (b.wheels[w].y - b.y) * std::cos(b.yaw);
        couple_b += b.wheels[w].drawbar_pull * -by;
        couple_l += l.wheels[w].drawbar_pull * -by;
      }
      CHECK(couple_b == Approx(couple_l).epsilon(1e-5).margin(1e-6 * b.scrub_moment));
    }
    INFO("energy: local " << local.energy << " J, optimal " << best.energy
                          << " J; largest gain on a step " << gained);
    CHECK(best.turn_shortfall == local.turn_shortfall);
    // Measured: Wong-Reece 178.02 J local, 174.85 J optimal (1.8 % less); Bekker 124.45 and
    // 122.41 J (1.6 % less: its inner side, which cannot brake, keeps local's slip 0 and pulls
    // more than its need, as local does; the outer side is optimised).
    CHECK(best.energy < 0.99 * local.energy);
  }
}
