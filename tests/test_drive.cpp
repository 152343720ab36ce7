// The quasi-static traverse (RPAT, seed 000; issue 14's validation list): on a uniform slope
// the steady drive is the report's local equilibrium; on flat ground it drives straight; a skid
// difference turns it at the rate the wheel speeds imply; it climbs a step of 0.3 wheel
// diameters; the energy is the integral of the power; bad starts are refused.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "drive_fixtures.hpp"
#include "terramech/error.hpp"
#include "terramech/io/json.hpp"
#include "terramech/models/lateral_force.hpp"
#include "terramech/models/slope.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/traverse/drive.hpp"
#include "terramech/traverse/drive_page.hpp"
#include "terramech/traverse/wheel_placement.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

using namespace terramech;
using test_fixtures::dem;
using test_fixtures::one_soil;

namespace {

const std::string kSource = TERRAMECH_SOURCE_DIR;
constexpr double kDeg = std::numbers::pi / 180.0;

Vehicle curiosity() {
  return load_vehicle_file(kSource + "/vehicles/curiosity.yaml");
}
Soil soil(const std::string& id) {
  return load_soil_file(kSource + "/soils/" + id + ".yaml");
}

}  // namespace

TEST_CASE("a wheel on a uniform slope touches it at the slope angle") {
  const double theta = 12.0 * kDeg;
  const HeightGrid g = dem(200, 200, 0.05, [&](double x, double) { return std::tan(theta) * x; });
  const WheelContact w = place_wheel(g, 5.0, 5.0, 0.0, 0.25, 0.4);
  CHECK(w.contact_angle == Approx(theta).epsilon(1e-4));
  // The axle is r / cos(theta) above the surface below it.
  CHECK(w.axle_height == Approx(std::tan(theta) * 5.0 + 0.25 / std::cos(theta)).epsilon(1e-6));
  const WheelContact down = place_wheel(g, 5.0, 5.0, std::numbers::pi, 0.25, 0.4);
  CHECK(down.contact_angle == Approx(-theta).epsilon(1e-4));
}

TEST_CASE("on a uniform slope the drive is the report's local equilibrium") {
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  const double theta = 10.0 * kDeg;
  const HeightGrid g = dem(400, 200, 0.05, [&](double x, double) { return std::tan(theta) * x; });
  for (const WheelModel model : {WheelModel::bekker, WheelModel::wong_reece}) {
    INFO(static_cast<int>(model));
    DriveOptions o;
    o.start_x = 6.0;
    o.start_y = 5.0;
    o.distance = 2.5;  // the rear wheels reach the front wheels' ruts after the 2.2 m wheelbase
    o.performance.speed = 0.05;
    o.performance.model = model;
    o.performance.equilibrium = Equilibrium::local;
    const DriveResult r = simulate_drive(v, g, one_soil(g, s), {s}, o);
    REQUIRE(r.status == DriveStatus::arrived);
    PerformanceOptions p = o.performance;
    p.slope = theta;
    const VehiclePerformance report = evaluate_vehicle(v, s, p);
    REQUIRE(report.operating_point.feasible);
    const DriveStep& last = r.steps.back();
    CHECK(last.pitch == Approx(theta).epsilon(1e-3));
    CHECK(last.roll == Approx(0.0).margin(1e-9));
    REQUIRE(last.wheels.size() == report.elements.size());
    for (std::size_t k = 0; k < last.wheels.size(); ++k) {
      CHECK(last.wheels[k].slip == Approx(report.elements[k].slip).epsilon(0.01));
      CHECK(last.wheels[k].normal_load == Approx(report.elements[k].normal_load).epsilon(0.01));
      CHECK(last.wheels[k].torque == Approx(report.elements[k].torque).epsilon(0.01));
    }
    CHECK(last.power == Approx(report.operating_point.electrical_power).epsilon(0.01));
    // Energy is the integral of the power over time.
    double integral = 0;
    for (const DriveStep& st : r.steps)
      integral += st.power * o.dt;
    CHECK(r.energy == Approx(integral).epsilon(1e-12));
    CHECK(r.duration == Approx(o.dt * static_cast<double>(r.steps.size())).epsilon(1e-12));
    // The pass map: in each rut the front wheel runs on virgin soil, the middle in its rut,
    // the rear in both, from the start (the rover came along its heading).
    for (std::size_t k = 0; k < last.wheels.size(); ++k) {
      CHECK(last.wheels[k].pass == static_cast<int>(k % 3) + 1);
      CHECK(r.steps.front().wheels[k].pass == static_cast<int>(k % 3) + 1);
    }
    // Starting on virgin soil, the following wheels reach the ruts only after the wheelbase.
    DriveOptions fresh = o;
    fresh.arrived_in_ruts = false;
    const DriveResult f = simulate_drive(v, g, one_soil(g, s), {s}, fresh);
    for (std::size_t k = 0; k < last.wheels.size(); ++k) {
      CHECK(f.steps.front().wheels[k].pass == 1);
      CHECK(f.steps.back().wheels[k].pass == static_cast<int>(k % 3) + 1);
    }
    if (model == WheelModel::bekker) CHECK(f.steps.front().power > 1.05 * last.power);
  }
}

TEST_CASE("on flat ground with equal wheel speeds the rover drives straight") {
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  const HeightGrid g = dem(300, 200, 0.05, [](double, double) { return 0.0; });
  DriveOptions o;
  o.start_x = 4.0;
  o.start_y = 5.0;
  o.heading = 0.0;
  o.distance = 6.0;
  o.performance.model = WheelModel::bekker;
  const DriveResult r = simulate_drive(v, g, one_soil(g, s), {s}, o);
  REQUIRE(r.status == DriveStatus::arrived);
  for (const DriveStep& st : r.steps) {
    CHECK(st.y == Approx(5.0).margin(1e-9));
    CHECK(st.yaw == Approx(0.0).margin(1e-12));
  }
  CHECK(r.distance == Approx(6.0).margin(o.performance.speed * o.dt));
}

TEST_CASE("the progress callback hears every step's time and changes nothing") {
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  const HeightGrid g = dem(300, 200, 0.05, [](double x, double) { return 0.05 * x; });
  DriveOptions o;
  o.start_x = 4.0;
  o.start_y = 5.0;
  o.distance = 3.0;
  o.performance.model = WheelModel::bekker;
  const DriveResult quiet = simulate_drive(v, g, one_soil(g, s), {s}, o);
  std::vector<double> heard;
  o.on_step = [&heard](double t) { heard.push_back(t); };
  const DriveResult told = simulate_drive(v, g, one_soil(g, s), {s}, o);
  REQUIRE(heard.size() == told.steps.size());
  for (std::size_t k = 0; k < heard.size(); ++k)
    CHECK(heard[k] == told.steps[k].t);
  REQUIRE(told.steps.size() == quiet.steps.size());
  REQUIRE_FALSE(told.steps.empty());
  CHECK(told.energy == quiet.energy);
  CHECK(told.steps.back().x == quiet.steps.back().x);
}

TEST_CASE("a skid-steer speed difference turns the rover at (v_R - v_L) / B") {
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  const HeightGrid g = dem(300, 300, 0.05, [](double, double) { return 0.0; });
  DriveOptions o;
  o.start_x = 7.5;
  o.start_y = 7.5;
  o.duration = 20.0;
  o.skid_difference = 0.01;
  o.performance.model = WheelModel::bekker;
  const DriveResult r = simulate_drive(v, g, one_soil(g, s), {s}, o);
  REQUIRE(r.status == DriveStatus::arrived);
  const double yaw_rate = o.skid_difference / r.track_width;
  const DriveStep& last = r.steps.back();
  // Each step turns by atan(dv dt / B); the last recorded step is before the last move.
  CHECK(last.yaw == Approx(std::atan(o.skid_difference * o.dt / r.track_width) *
                           static_cast<double>(r.steps.size() - 1))
                        .epsilon(1e-9));
  CHECK(last.yaw / last.t == Approx(yaw_rate).epsilon(1e-4));
}

TEST_CASE("a step of 0.3 wheel diameters is climbed, the torque peaks on it") {
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");  // the MarsSim rover simulation's sand
  const double height = 0.3 * v.wheels->diameter;
  const HeightGrid g =
      dem(400, 200, 0.05, [&](double x, double) { return x > 8.0 ? height : 0.0; });
  DriveOptions o;
  o.start_x = 5.0;
  o.start_y = 5.0;
  o.distance = 7.0;
  o.performance.model = WheelModel::bekker;
  const DriveResult r = simulate_drive(v, g, one_soil(g, s), {s}, o);
  INFO(r.reason);
  REQUIRE(r.status == DriveStatus::arrived);
  CHECK(r.steps.back().z - r.steps.front().z == Approx(height).epsilon(1e-6));
  // The largest torque of the drive is at a step where some wheel touches the edge.
  std::size_t peak = 0;
  double best = 0;
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    for (const DriveWheel& w : r.steps[k].wheels) {
      if (w.torque > best) {
        best = w.torque;
        peak = k;
      }
    }
  }
  double steepest = 0;
  for (const DriveWheel& w : r.steps[peak].wheels)
    steepest = std::max(steepest, w.contact_angle);
  CHECK(steepest > 20.0 * kDeg);
  CHECK(best > 1.5 * r.steps.front().wheels.front().torque);
}

TEST_CASE("bad drives are refused") {
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  const HeightGrid g = dem(100, 100, 0.05, [](double, double) { return 0.0; });
  DriveOptions o;
  o.start_x = 2.5;
  o.start_y = 2.5;
  o.distance = 1.0;
  o.performance.model = WheelModel::bekker;
  DriveOptions off = o;
  off.start_x = -10.0;
  CHECK_THROWS_AS(simulate_drive(v, g, one_soil(g, s), {s}, off), InputError);
  DriveOptions stop = o;
  stop.performance.speed = 0.0;
  CHECK_THROWS_AS(simulate_drive(v, g, one_soil(g, s), {s}, stop), InputError);
  DriveOptions forever = o;
  forever.distance.reset();
  CHECK_THROWS_AS(simulate_drive(v, g, one_soil(g, s), {s}, forever), InputError);
  const Vehicle yutu = load_vehicle_file(kSource + "/vehicles/yutu.yaml");  // no wheelbase
  CHECK_THROWS_AS(simulate_drive(yutu, g, one_soil(g, s), {s}, o), InputError);
  // Driving off the edge is reported, not an error.
  DriveOptions far = o;
  far.distance = 10.0;
  CHECK(simulate_drive(v, g, one_soil(g, s), {s}, far).status == DriveStatus::left_map);
}

TEST_CASE("waypoints are followed in order by skid steering, and the drive stops at the last") {
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  const HeightGrid g = dem(400, 400, 0.05, [](double, double) { return 0.0; });
  DriveOptions o;
  o.start_x = 5.0;
  o.start_y = 5.0;
  o.performance.speed = 0.1;
  o.waypoints = {{12.0, 8.0}, {14.0, 15.0}, {6.0, 14.0}};
  o.performance.model = WheelModel::bekker;
  const DriveResult r = simulate_drive(v, g, one_soil(g, s), {s}, o);
  INFO(r.reason);
  REQUIRE(r.status == DriveStatus::arrived);
  std::size_t next = 0;
  for (const DriveStep& st : r.steps) {
    if (next < o.waypoints.size() &&
        std::hypot(st.x - o.waypoints[next][0], st.y - o.waypoints[next][1]) <=
            o.waypoint_tolerance + o.performance.speed * o.dt) {
      ++next;
    }
  }
  CHECK(next == o.waypoints.size());
  // The path is not much longer than the polyline through the points.
  double polyline = std::hypot(12.0 - 5.0, 8.0 - 5.0) + std::hypot(2.0, 7.0) + std::hypot(8.0, 1.0);
  CHECK(r.distance < 1.3 * polyline);
}

TEST_CASE(
    "a rocker-bogie: a bump under one middle wheel tilts the bogie, half the rocker, a "
    "sixth of the body's pitch, and keeps every load") {
  Vehicle v = curiosity();
  REQUIRE(v.chassis);
  REQUIRE(v.chassis->suspension == Chassis::Suspension::rocker_bogie);
  const Soil s = soil("marssim-sand");
  const double r = 0.5 * v.wheels->diameter;
  const double h = 0.1;
  double track = 0;
  bool assumed = false;
  const auto body = wheel_positions(v, track, assumed);
  // The left middle wheel (rut 0, axle 1) stands on a flat patch h high.
  const double cx = 10.0 + body[1][0], cy = 5.0 + body[1][1];
  const HeightGrid g = dem(400, 200, 0.05, [&](double x, double y) {
    return std::abs(x - cx) < 0.5 && std::abs(y - cy) < 0.4 ? h : 0.0;
  });
  DriveOptions o;
  o.start_x = 10.0;
  o.start_y = 5.0;
  o.duration = 0.1;
  o.performance.model = WheelModel::bekker;
  const DriveResult d = simulate_drive(v, g, one_soil(g, s), {s}, o);
  REQUIRE(d.steps.size() == 1);
  const DriveStep& st = d.steps.front();
  // Axles at x = 1.1, 0, -1.1 m; bogie pivot -0.55 m, rocker pivot 0 m (the defaults). The
  // left bogie pivot rises h/2, the left rocker turns by -(h/2)/1.65, the body by half of it;
  // the left rocker pivot rises (h/2)(1.1/1.65) = h/3. The roll is the Euler angle about the
  // pitched x axis, atan(q cos(pitch)) for the pivots' rise q across the track.
  const double pitch = std::atan(-0.5 * (0.5 * h) / 1.65);
  CHECK(st.pitch == Approx(pitch).epsilon(1e-6));
  CHECK(st.roll == Approx(std::atan((h / 3.0) / track * std::cos(pitch))).epsilon(1e-6));
  CHECK(st.z == Approx(r + h / 6.0).epsilon(1e-6));
  const double sixth = weight(v) / 6.0;
  for (const DriveWheel& w : st.wheels) {
    // Each wheel carries a sixth of the weight vertically, W/6 cos(gamma) across its contact.
    CHECK(w.normal_load == Approx(sixth * std::cos(w.contact_angle)).epsilon(1e-9));
  }
}

TEST_CASE("the chassis section is read strictly") {
  const std::string base =
      "id: rover\nname: Rover\nsource: test\ngravity: earth\nmass: 100 kg\nlocomotion: wheeled\n"
      "wheels: {count: 6, diameter: 30 cm, width: 10 cm, per_rut: 3}\n"
      "geometry: {wheelbase: 1 m, track_width: 1 m}\n";
  const Vehicle ok = parse_vehicle(
      base +
          "chassis:\n  suspension: rocker-bogie\n  bogie_pivot: -25 cm\n"
          "  wheel_positions: [[0.5 m, 0.5 m], [0 m, 0.5 m], [-0.5 m, 0.5 m], [0.5 m, -0.5 m], "
          "[0 m, -0.5 m], [-0.5 m, -0.5 m]]\n",
      "rover.yaml", "");
  REQUIRE(ok.chassis);
  CHECK(*ok.chassis->bogie_pivot == Approx(-0.25));
  CHECK(ok.chassis->wheel_positions.size() == 6);
  CHECK(ok.chassis->wheel_positions[3][1] == Approx(-0.5));
  const auto bad = [&](const std::string& chassis) {
    try {
      (void)parse_vehicle(base + chassis, "rover.yaml", "");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(bad("chassis: {suspension: springs}\n"), Catch::Contains("rigid or rocker-bogie"));
  CHECK_THAT(bad("chassis: {suspension: rigid, wheel_positions: [[0 m, 0 m]]}\n"),
             Catch::Contains("6 [x, y] pairs"));
  CHECK_THAT(bad("chassis: {suspension: rigid, bogie_pivot: 3}\n"), Catch::Contains("bogie_pivot"));
  CHECK_THAT(bad("chassis: {suspension: rigid, pivot: 3 m}\n"), Catch::Contains("rover.yaml:9"));
}

TEST_CASE("the Wong-Reece table reproduces the stress integrals on the drive") {
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  const double theta = 15.0 * kDeg;
  // A slope with a bump: loads and contact angles vary from wheel to wheel and step to step.
  const HeightGrid g = dem(300, 200, 0.05, [&](double x, double) {
    return std::tan(theta) * x + 0.08 * std::exp(-(x - 7.5) * (x - 7.5) / 0.1);
  });
  DriveOptions o;
  o.start_x = 6.0;
  o.start_y = 5.0;
  o.distance = 1.5;
  o.performance.speed = 0.05;
  o.dt = 1.0;
  o.performance.model = WheelModel::wong_reece;
  o.performance.equilibrium = Equilibrium::local;
  DriveOptions exact = o;
  exact.tabulate_wong_reece = false;
  const DriveResult a = simulate_drive(v, g, one_soil(g, s), {s}, exact);
  const DriveResult b = simulate_drive(v, g, one_soil(g, s), {s}, o);
  REQUIRE(a.steps.size() == b.steps.size());
  for (std::size_t n = 0; n < a.steps.size(); ++n) {
    for (std::size_t k = 0; k < a.steps[n].wheels.size(); ++k) {
      const DriveWheel& x = a.steps[n].wheels[k];
      const DriveWheel& y = b.steps[n].wheels[k];
      // Slips every 0.01 and loads every 10 %: within 0.5 % (and 1e-3 of slip).
      CHECK(y.slip == Approx(x.slip).epsilon(0.005).margin(1e-3));
      CHECK(y.torque == Approx(x.torque).epsilon(0.005));
      CHECK(y.sinkage == Approx(x.sinkage).epsilon(0.005));
    }
    CHECK(b.steps[n].power == Approx(a.steps[n].power).epsilon(0.005));
  }
}

TEST_CASE("a later traverse sees the ruts of an earlier one") {
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  const HeightGrid g = dem(300, 200, 0.05, [](double, double) { return 0.0; });
  DriveOptions o;
  o.start_x = 5.0;
  o.start_y = 5.0;
  o.distance = 3.0;
  o.performance.model = WheelModel::bekker;
  const DriveResult first = simulate_drive(v, g, one_soil(g, s), {s}, o);
  REQUIRE(first.status == DriveStatus::arrived);
  DriveOptions again = o;
  again.prior_passes = pass_counts(first.passes);
  const DriveResult second = simulate_drive(v, g, one_soil(g, s), {s}, again);
  // The first traverse's wheels all ran over the second's start: the front wheels now run at
  // pass 4 (three wheels a rut before them), in a rut as deep as they sink, so with no
  // compaction and no bulldozing they need less power.
  for (std::size_t k = 0; k < 6; k += 3)
    CHECK(second.steps.front().wheels[k].pass == 4);
  CHECK(second.steps.back().power < first.steps.back().power);
  // Without the multi-pass model every wheel is on virgin soil.
  DriveOptions none = again;
  none.performance.multipass = false;
  const DriveResult virgin = simulate_drive(v, g, one_soil(g, s), {s}, none);
  REQUIRE_FALSE(virgin.steps.empty());
  for (const auto& w : virgin.steps.back().wheels)
    CHECK(w.pass == 1);
}

TEST_CASE("steered wheels turn at the sharpest turn their steering angle allows") {
  Vehicle v = curiosity();
  v.chassis.reset();  // a rigid chassis: wheels placed from wheelbase and track
  const Soil s = soil("marssim-sand");
  const HeightGrid g = dem(400, 400, 0.05, [](double, double) { return 0.0; });
  for (const SteeringKind kind : {SteeringKind::ackermann, SteeringKind::four_wheel}) {
    INFO(static_cast<int>(kind));
    v.steering = Steering{kind, 25.0 * kDeg, std::nullopt};
    DriveOptions o;
    o.start_x = 10.0;
    o.start_y = 10.0;
    o.heading = 0.0;
    o.waypoints = {{0.0, 10.0}};  // straight behind: the sharpest left turn
    o.duration = 1.5;
    o.performance.model = WheelModel::bekker;
    const DriveResult r = simulate_drive(v, g, one_soil(g, s), {s}, o);
    REQUIRE(r.steps.size() > 10);
    // Curiosity: wheelbase 2.2 m, track 2.3 m (width less a wheel width). The inner front
    // wheel points at the turn centre: R = a / tan(25 deg) + B / 2 with a the wheelbase
    // (Ackermann, centre on the rear axle) or half of it (four-wheel, centre mid-wheelbase).
    const double a = kind == SteeringKind::ackermann ? 2.2 : 1.1;
    const double radius = a / std::tan(25.0 * kDeg) + 1.15;
    const DriveStep& st = r.steps[10];
    CHECK(st.yaw == Approx(10 * o.dt * o.performance.speed / radius).epsilon(1e-9));
    // The wheels roll without scrubbing: the outer ones faster, in proportion to their
    // distance from the centre.
    const auto& w = st.wheels;
    CHECK(w[3].power > w[0].power);  // rut 1 is the right (outer) side
  }
  v.steering = Steering{SteeringKind::ackermann, std::nullopt, std::nullopt};
  DriveOptions o;
  o.start_x = 10.0;
  o.start_y = 10.0;
  o.waypoints = {{0.0, 10.0}};
  CHECK_THROWS_WITH(simulate_drive(v, g, one_soil(g, s), {s}, o),
                    Catch::Contains("no steering.max_steer_angle"));
}

TEST_CASE("across a side slope the rover slides down at the slip angle that holds it") {
  // Ishigami et al. 2007's slip-angle wheel (models/lateral_force.hpp) holds the weight's
  // lateral component W sin(roll); the rover then moves v tan(beta) towards the low side.
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  const LateralForceSoil ls = make_lateral_force_soil(s, v.gravity);
  double last_drift = 0.0;
  for (const double phi_deg : {5.0, 10.0, 15.0}) {
    INFO(phi_deg);
    const double phi = phi_deg * kDeg;
    const HeightGrid g = dem(300, 300, 0.05, [&](double, double y) { return std::tan(phi) * y; });
    DriveOptions o;
    o.start_x = 5.0;
    o.start_y = 7.0;
    o.distance = 1.0;
    o.dt = 1.0;
    o.performance.model = WheelModel::bekker;
    const DriveResult r = simulate_drive(v, g, one_soil(g, s), {s}, o);
    REQUIRE(r.status == DriveStatus::arrived);
    const DriveStep& st = r.steps.back();
    CHECK(st.roll == Approx(phi).epsilon(1e-6));
    REQUIRE(st.drift > 0.0);
    // The lateral forces at that slip angle, straight from the model at each wheel's own load
    // and slip, carry W sin(phi) (the table interpolates over slip angle and slip and scales the
    // static load's force with the load: 3 %).
    double held = 0.0;
    for (const DriveWheel& w : st.wheels)
      held += -lateral_forces(ls, 0.25, 0.4, w.normal_load, w.slip, st.drift).lateral;
    CHECK(held == Approx(weight(v) * std::sin(phi)).epsilon(0.03));
    // It moved downhill (towards -y) by tan(beta) per metre driven, along the slope: in plan
    // cos(phi) of that.
    CHECK(r.steps.back().y - r.steps.front().y ==
          Approx(-std::tan(st.drift) * std::cos(phi) * (st.x - r.steps.front().x)).epsilon(1e-6));
    CHECK(st.drift > last_drift);
    last_drift = st.drift;
  }
  // Too steep across: the wheels cannot hold it.
  const HeightGrid steep =
      dem(300, 300, 0.05, [&](double, double y) { return std::tan(40.0 * kDeg) * y; });
  DriveOptions o;
  o.start_x = 5.0;
  o.start_y = 7.0;
  o.distance = 1.0;
  o.performance.model = WheelModel::bekker;
  Vehicle wide = v;
  wide.geometry.cg_height = 0.1;  // a low CG, so that it slides before it tips
  const DriveResult r = simulate_drive(wide, steep, one_soil(steep, s), {s}, o);
  CHECK(r.status == DriveStatus::stuck);
  CHECK_THAT(r.reason, Catch::Contains("slides down the side slope"));
}

TEST_CASE("a skid turn's scrub is carried by a couple of the wheels' pulls, at its power") {
  // The turning resistance of skid steering (Wong, Theory of Ground Vehicles: outer thrust
  // f_r W/2 + M_r/B, inner f_r W/2 - M_r/B), with M_r from the wheels' lateral forces at their
  // slip angles (Ishigami et al. 2007, models/lateral_force.hpp): docs/traverse.md, "Skid turns".
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  const HeightGrid g = dem(300, 300, 0.05, [](double, double) { return 0.0; });
  const LateralForceSoil ls = make_lateral_force_soil(s, v.gravity);
  for (const WheelModel model : {WheelModel::wong_reece, WheelModel::bekker}) {
    INFO(static_cast<int>(model));
    DriveOptions o;
    o.start_x = 7.5;
    o.start_y = 7.5;
    o.duration = 4.0;
    o.performance.model = model;
    o.performance.speed = 0.05;  // the skid difference below is 40 % of it
    o.performance.equilibrium = Equilibrium::local;
    const DriveResult straight = simulate_drive(v, g, one_soil(g, s), {s}, o);
    o.skid_difference = 0.02;
    const DriveResult turn = simulate_drive(v, g, one_soil(g, s), {s}, o);
    REQUIRE(turn.status == DriveStatus::arrived);
    const DriveStep& st = turn.steps[turn.steps.size() / 2];
    const double yaw_rate = o.skid_difference / turn.track_width;
    // The moment of the model's own lateral forces at each wheel's load, slip and slip angle.
    double moment = 0.0, couple = 0.0;
    for (const DriveWheel& w : st.wheels) {
      const double bx = (w.x - st.x) * std::cos(st.yaw) + (w.y - st.y) * std::sin(st.yaw);
      const double by = -(w.x - st.x) * std::sin(st.yaw) + (w.y - st.y) * std::cos(st.yaw);
      const double vx =
          o.performance.speed - 0.5 * o.skid_difference * by / (0.5 * turn.track_width);
      const double beta = std::atan(std::abs(yaw_rate * bx) / vx);
      const LateralForces f = lateral_forces(ls, 0.5 * v.wheels->diameter, v.wheels->width,
                                             w.normal_load, std::max(0.0, w.slip), beta, 1e-6);
      moment += std::abs(f.lateral) * std::abs(bx);
      couple += w.drawbar_pull * -by;
      // The outer (right, faster) wheels slip more than the inner.
      if (by < 0.0) CHECK(w.slip > straight.steps[straight.steps.size() / 2].wheels[0].slip);
    }
    CHECK(st.scrub_moment == Approx(moment).epsilon(0.05));
    if (model == WheelModel::wong_reece) {
      // On level ground each wheel's pull is its share of the couple: their moment is M.
      CHECK_FALSE(turn.turn_shortfall);
      CHECK(couple == Approx(st.scrub_moment).epsilon(1e-3));
      // The turn costs at least the couple's power M * omega beyond driving straight (the outer
      // wheels' extra slip costs more than the inner wheels' braking saves).
      const double extra = st.power - straight.steps[straight.steps.size() / 2].power;
      CHECK(extra > st.scrub_moment * yaw_rate / o.performance.efficiency);
      // A gentler turn scrubs at smaller slip angles: less moment and less power.
      DriveOptions gentle = o;
      gentle.skid_difference = 0.01;
      const DriveResult g2 = simulate_drive(v, g, one_soil(g, s), {s}, gentle);
      const DriveStep& st2 = g2.steps[g2.steps.size() / 2];
      CHECK(st2.scrub_moment < st.scrub_moment);
      CHECK(st2.power < st.power);
      CHECK(st2.power > straight.steps[straight.steps.size() / 2].power);
    } else {
      // The closed-form wheel has no braking thrust: the inner side's braking is missing, said.
      REQUIRE(turn.turn_shortfall == (couple < 0.99 * st.scrub_moment));
    }
  }
}

TEST_CASE("a rocker-bogie with a known CG height transfers load uphill by its own statics") {
  // The rocker's and the bogie's moment balances (docs/traverse.md, "Rocker-bogie loads"). The
  // CG height of 1 m is a test value, not Curiosity's (its sources do not give it).
  Vehicle v = curiosity();
  v.geometry.cg_height = 1.0;
  const Soil s = soil("marssim-sand");
  const double w = weight(v);
  PerformanceOptions p;
  p.model = WheelModel::bekker;
  p.equilibrium = Equilibrium::local;
  // Level: the lever-arm shares, a third of a side each (bogie pivot midway, rocker pivot where
  // the front wheel carries a third).
  const VehiclePerformance level = evaluate_vehicle(v, s, p);
  for (const auto& e : level.elements)
    CHECK(e.normal_load == Approx(w / 6.0).epsilon(1e-12));
  for (const double deg : {5.0, 10.0, 15.0}) {
    INFO(deg);
    p.slope = deg * kDeg;
    const VehiclePerformance r = evaluate_vehicle(v, s, p);
    REQUIRE(r.elements.size() == 6);
    // The whole rover's balance about the rocker pivot (x = 0): the normal loads carry the
    // weight's normal component and its moment W h sin(theta) (the wheels' tangential forces act
    // at the ground, the weight's along-slope component at the CG).
    double normal = 0.0, moment = 0.0;
    const double x[3] = {1.1, 0.0, -1.1};  // wheel centres, 2.2 m wheelbase
    for (std::size_t k = 0; k < 6; ++k) {
      normal += r.elements[k].normal_load;
      moment += r.elements[k].normal_load * x[k % 3];
    }
    CHECK(normal == Approx(w * std::cos(p.slope)).epsilon(1e-12));
    CHECK(moment == Approx(-w * 1.0 * std::sin(p.slope)).epsilon(1e-9));
    // Uphill the front wheels unload and the rear ones load.
    CHECK(r.elements[0].normal_load < w * std::cos(p.slope) / 6.0);
    CHECK(r.elements[2].normal_load > w * std::cos(p.slope) / 6.0);
  }
  // The front wheel lifts when tan(theta) > L_b / (h - r) = 0.55 / 0.75: the rover tips over.
  p.slope = std::atan(0.55 / 0.75) + 0.5 * kDeg;
  CHECK(evaluate_vehicle(v, s, p).tipped);
  p.slope = std::atan(0.55 / 0.75) - 0.5 * kDeg;
  CHECK_FALSE(evaluate_vehicle(v, s, p).tipped);

  // The drive on a uniform slope has the report's loads.
  const double theta = 10.0 * kDeg;
  const HeightGrid g = dem(300, 200, 0.05, [&](double x, double) { return std::tan(theta) * x; });
  DriveOptions o;
  o.start_x = 6.0;
  o.start_y = 5.0;
  o.distance = 0.5;
  o.performance = p;
  o.performance.slope = 0.0;
  const DriveResult d = simulate_drive(v, g, one_soil(g, s), {s}, o);
  REQUIRE(d.status == DriveStatus::arrived);
  p.slope = theta;
  const VehiclePerformance r = evaluate_vehicle(v, s, p);
  for (std::size_t k = 0; k < 6; ++k)
    CHECK(d.steps.back().wheels[k].normal_load == Approx(r.elements[k].normal_load).epsilon(0.01));

  // Across a slope the low side carries more, by the roll's moment W h tan(roll) over the track.
  const double phi = 10.0 * kDeg;
  const HeightGrid across =
      dem(300, 300, 0.05, [&](double, double y) { return std::tan(phi) * y; });
  o.start_y = 7.5;
  const DriveResult side = simulate_drive(v, across, one_soil(across, s), {s}, o);
  REQUIRE(side.status == DriveStatus::arrived);
  const DriveStep& st = side.steps.back();
  double high = 0.0, low = 0.0;
  for (const DriveWheel& wh : st.wheels)
    (wh.y > st.y ? high : low) += wh.normal_load;
  CHECK(st.roll == Approx(phi).epsilon(1e-3));
  CHECK((low - high) / (low + high) ==
        Approx(2.0 * 1.0 * std::tan(st.roll) / d.track_width).epsilon(1e-6));
  // Normal to the slope: the weight's component W cos(roll).
  CHECK(low + high == Approx(w * std::cos(st.roll)).epsilon(1e-6));
}

TEST_CASE("with unequal axle loads each wheel compacts only below the ruts ahead of it") {
  // Issue 29, defect 1: a wheel's own mark was taken for the rut ahead of it, so a heavier
  // following wheel compacted nothing once it had marked its cell, and the energy depended on
  // the time step. Curiosity with a CG height of 1 m (a test value) on 10 deg: the drive's
  // energy per metre is the report's (Bekker, multi-pass, local equilibrium) at every dt.
  Vehicle v = curiosity();
  v.geometry.cg_height = 1.0;
  const Soil s = soil("marssim-sand");
  const double theta = 10.0 * kDeg;
  const HeightGrid g = dem(300, 200, 0.05, [&](double x, double) { return std::tan(theta) * x; });
  PerformanceOptions p;
  p.model = WheelModel::bekker;
  p.equilibrium = Equilibrium::local;
  p.slope = theta;
  const VehiclePerformance report = evaluate_vehicle(v, s, p);
  REQUIRE(report.operating_point.feasible);
  for (const double dt : {0.1, 0.5, 1.0}) {
    INFO("dt " << dt);
    DriveOptions o;
    o.start_x = 6.0;
    o.start_y = 5.0;
    o.distance = 3.0;
    o.dt = dt;
    o.performance = p;
    o.performance.slope = 0.0;
    const DriveResult d = simulate_drive(v, g, one_soil(g, s), {s}, o);
    REQUIRE(d.status == DriveStatus::arrived);
    CHECK(d.energy / d.distance == Approx(report.operating_point.energy_per_metre).epsilon(0.005));
  }
}

TEST_CASE("the start's sub-centimetre offset does not move a wheel out of the rut ahead") {
  // Issue 29, defect 1: an Apollo LRV with a track width and a CG height (test values) on
  // flat ground; moving the start 13 mm sideways put one rear wheel on virgin soil.
  Vehicle v = load_vehicle_file(kSource + "/vehicles/apollo-lrv.yaml");
  v.geometry.track_width = 1.83;
  v.geometry.cg_height = 0.6;
  const Soil s = soil("lunar-regolith");
  const HeightGrid g = dem(300, 300, 0.05, [](double, double) { return 0.0; });
  PerformanceOptions p;
  p.model = WheelModel::bekker;
  const VehiclePerformance report = evaluate_vehicle(v, s, p);
  REQUIRE(report.operating_point.feasible);
  for (const double dy : {0.0, 0.013, -0.013, 0.024, 0.0071}) {
    INFO("offset " << dy);
    DriveOptions o;
    o.start_x = 5.0;
    o.start_y = 7.5 + dy;
    o.distance = 1.0;
    o.performance = p;
    const DriveResult d = simulate_drive(v, g, one_soil(g, s), {s}, o);
    REQUIRE(d.status == DriveStatus::arrived);
    CHECK(d.energy / d.distance == Approx(report.operating_point.energy_per_metre).epsilon(0.005));
    for (const DriveStep& st : d.steps)
      for (std::size_t k = 0; k < st.wheels.size(); ++k)
        CHECK(st.wheels[k].pass == static_cast<int>(k % 2) + 1);
  }
}

TEST_CASE("on a slope the body moves over the ground at the commanded speed") {
  // Issue 29, defect 2: the body advanced v dt horizontally, so it moved faster than its
  // wheels along the ground. On 20 deg the body's speed along the ground is the commanded
  // speed, and the horizontal distance is cos(20 deg) of the distance along the ground.
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  const double theta = 20.0 * kDeg;
  const HeightGrid g = dem(300, 200, 0.05, [&](double x, double) { return std::tan(theta) * x; });
  DriveOptions o;
  o.start_x = 5.0;
  o.start_y = 5.0;
  o.distance = 1.0;
  o.performance.model = WheelModel::wong_reece;
  const DriveResult d = simulate_drive(v, g, one_soil(g, s), {s}, o);
  REQUIRE(d.status == DriveStatus::arrived);
  CHECK(d.distance == Approx(1.0).epsilon(1e-9));
  CHECK(d.horizontal_distance == Approx(std::cos(theta)).epsilon(1e-6));
  const DriveStep& a = d.steps.front();
  const DriveStep& b = d.steps.back();
  CHECK(std::hypot(b.x - a.x, b.y - a.y) ==
        Approx(std::cos(theta) * o.performance.speed * (b.t - a.t)).epsilon(1e-6));
  for (const DriveStep& st : d.steps)
    CHECK(st.speed == Approx(o.performance.speed).epsilon(1e-9));
  // The energy to reach a point is the report's energy per metre along the ground.
  PerformanceOptions p = o.performance;
  p.slope = theta;
  const VehiclePerformance r = evaluate_vehicle(v, s, p);
  REQUIRE(r.operating_point.feasible);
  CHECK(d.energy / d.distance == Approx(r.operating_point.energy_per_metre).epsilon(0.01));
}

TEST_CASE("a rigid chassis with a CG height moves load to the low side of a side slope") {
  // Issue 29, gap 4: every wheel had W/4 across a slope. Statics of a rigid rover across a
  // slope phi, CG height h over the middle of a track B: the normal loads carry W cos(phi) and
  // their moment about the centre line balances the weight's lateral component at h:
  // (N_low - N_high) B / 2 = W h sin(phi). An Apollo LRV with a track width of 1.83 m and a
  // CG height of 0.6 m (test values) on 10 deg across.
  Vehicle v = load_vehicle_file(kSource + "/vehicles/apollo-lrv.yaml");
  const double b = 1.83, h = 0.6, phi = 10.0 * kDeg;
  v.geometry.track_width = b;
  v.geometry.cg_height = h;
  const Soil s = soil("lunar-regolith");
  const HeightGrid g = dem(300, 300, 0.05, [&](double, double y) { return std::tan(phi) * y; });
  DriveOptions o;
  o.start_x = 5.0;
  o.start_y = 7.5;
  o.duration = 0.1;
  o.performance.model = WheelModel::bekker;
  const DriveResult d = simulate_drive(v, g, one_soil(g, s), {s}, o);
  REQUIRE_FALSE(d.steps.empty());
  const DriveStep& st = d.steps.front();
  REQUIRE(st.roll == Approx(phi).epsilon(1e-9));
  double high = 0.0, low = 0.0;
  for (const DriveWheel& w : st.wheels)
    (w.y > st.y ? high : low) += w.normal_load;
  const double w = weight(v);
  CHECK(high + low == Approx(w * std::cos(phi)).epsilon(1e-9));
  CHECK((low - high) * 0.5 * b == Approx(w * h * std::sin(phi)).epsilon(1e-9));
  // Without a CG height the sides stay equal.
  v.geometry.cg_height.reset();
  const DriveResult even = simulate_drive(v, g, one_soil(g, s), {s}, o);
  REQUIRE_FALSE(even.steps.empty());
  for (const DriveWheel& wh : even.steps.front().wheels)
    CHECK(wh.normal_load == Approx(w * std::cos(phi) / 4.0).epsilon(1e-9));
}

TEST_CASE("at small side slopes the drift is the exact model's, side bulldozing included") {
  // Issue 29, gap 5: the side-slip table interpolated across the jump of Ishigami's side
  // bulldozing at slip angle 0 (it acts with the sign of the angle), so at 1 deg across it gave
  // 0.33 deg of drift where the model's own forces just off 0 were twice what is needed. The
  // exact model: the smallest common slip angle at which the wheels' lateral forces, each at
  // its own load and slip, carry W cos(pitch) sin(roll); 0 when the side bulldozing alone
  // (angle 0+) does.
  const Vehicle v = curiosity();
  int held_by_bulldozing = 0;
  for (const char* id : {"marssim-sand", "toyoura-sand-ishigami", "lete-sand", "dry-sand-lll"})
    for (const double phi_deg : {1.0, 2.0, 3.0, 5.0, 8.0}) {
      INFO(id << " " << phi_deg);
      const Soil s = soil(id);
      const LateralForceSoil ls = make_lateral_force_soil(s, v.gravity);
      const double phi = phi_deg * kDeg;
      const HeightGrid g = dem(300, 300, 0.05, [&](double, double y) { return std::tan(phi) * y; });
      DriveOptions o;
      o.start_x = 5.0;
      o.start_y = 7.0;
      o.duration = 0.1;
      o.performance.model = WheelModel::bekker;
      const DriveResult r = simulate_drive(v, g, one_soil(g, s), {s}, o);
      REQUIRE(r.status == DriveStatus::arrived);
      const DriveStep& st = r.steps.back();
      const auto held = [&](double beta) {
        double f = 0.0;
        for (const DriveWheel& w : st.wheels)
          f += -lateral_forces(ls, 0.25, 0.4, w.normal_load, w.slip, beta).lateral;
        return f - weight(v) * std::sin(phi);
      };
      double exact = 0.0;
      if (held(1e-9) >= 0.0) {
        ++held_by_bulldozing;
      } else {
        double lo = 1e-9, hi = 40.0 * kDeg;
        for (int k = 0; k < 60; ++k)
          (held(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
        exact = 0.5 * (lo + hi);
      }
      CHECK(st.drift == Approx(exact).epsilon(0.03).margin(1e-9));
    }
  CHECK(held_by_bulldozing > 0);
}

TEST_CASE("a soil's published lateral modulus sets the drift, and an assumed one is said") {
  // Issue 29: the lateral shear modulus k_y was K on every soil. Toyoura sand has Ishigami et
  // al.'s (2007, Table I as quoted in the reference models.md) k_y = 0.013 + 0.020 beta m
  // against K = 3.6 cm: the stiffer lateral shear holds the rover at a smaller slip angle.
  const Vehicle v = curiosity();
  const Soil published = soil("toyoura-sand-ishigami");
  REQUIRE(published.lateral);
  CHECK(published.lateral->k_y0 == Approx(0.013).epsilon(1e-12));
  CHECK(published.lateral->k_y1 == Approx(0.020).epsilon(1e-12));
  Soil assumed = published;
  assumed.lateral.reset();
  const double phi = 10.0 * kDeg;
  const HeightGrid g = dem(300, 300, 0.05, [&](double, double y) { return std::tan(phi) * y; });
  DriveOptions o;
  o.start_x = 5.0;
  o.start_y = 7.0;
  o.duration = 0.1;
  o.performance.model = WheelModel::bekker;
  const DriveResult a = simulate_drive(v, g, one_soil(g, published), {published}, o);
  const DriveResult b = simulate_drive(v, g, one_soil(g, assumed), {assumed}, o);
  REQUIRE(a.status == DriveStatus::arrived);
  REQUIRE(b.status == DriveStatus::arrived);
  CHECK(a.steps.back().drift > 0.0);
  CHECK(a.steps.back().drift < 0.75 * b.steps.back().drift);
  const auto says = [](const DriveResult& r) {
    return std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
      return w.find("lateral shear modulus k_y is taken equal to K") != std::string::npos;
    });
  };
  CHECK_FALSE(says(a));
  CHECK(says(b));
}

TEST_CASE("under local equilibrium the drive and the report climb to the same slope") {
  // Issue 29, gap 3: the drive fell back to a common slip where a wheel alone could not balance,
  // so it climbed past the report's local maximum slope (23.37 deg for Curiosity on MarsSim
  // sand, Bekker). Both now push together there: one maximum slope, to 0.1 deg; below it both
  // say that the wheels push together above the slope where every wheel balances alone.
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  // The same agreement, to 0.1 deg, with Wong-Reece wheels.
  for (const WheelModel model : {WheelModel::wong_reece, WheelModel::bekker}) {
    INFO(wheel_model_name(model));
    PerformanceOptions p;
    p.model = model;
    p.equilibrium = Equilibrium::local;
    const MaxSlope max = max_climbable_slope(v, make_soil_model(s, v.gravity), p);
    REQUIRE(max.level_ok);
    const auto drive_at = [&](double theta) {
      const HeightGrid g =
          dem(300, 200, 0.05, [&](double x, double) { return std::tan(theta) * x; });
      DriveOptions o;
      o.start_x = 5.0;
      o.start_y = 5.0;
      o.distance = 0.5;
      o.performance = p;
      return simulate_drive(v, g, one_soil(g, s), {s}, o);
    };
    REQUIRE(max.each_balanced);
    const DriveResult below = drive_at(max.slope - 0.1 * kDeg);
    CHECK(below.status == DriveStatus::arrived);
    CHECK(drive_at(max.slope + 0.1 * kDeg).status == DriveStatus::stuck);
    if (model == WheelModel::wong_reece) continue;
    CHECK(*max.each_balanced < max.slope - 1.0 * kDeg);
    CHECK(below.common_steps == below.steps.size());
    // Between the two slopes the report pushes together too, and the drive's power is its.
    const double between = 0.5 * (*max.each_balanced + max.slope);
    p.slope = between;
    const VehiclePerformance r = evaluate_vehicle(v, s, p);
    REQUIRE(r.operating_point.feasible);
    CHECK(r.operating_point.pushed_together);
    const DriveResult d = drive_at(between);
    REQUIRE(d.status == DriveStatus::arrived);
    CHECK(d.steps.back().power == Approx(r.operating_point.electrical_power).epsilon(0.01));
    // Below the slope where each wheel balances alone, neither pushes together.
    p.slope = *max.each_balanced - 0.5 * kDeg;
    CHECK_FALSE(evaluate_vehicle(v, s, p).operating_point.pushed_together);
    const DriveResult alone = drive_at(p.slope);
    REQUIRE(alone.status == DriveStatus::arrived);
    CHECK(alone.common_steps == 0);
  }
}

TEST_CASE("a skid turn's step depends on its pose, not on the steps before it") {
  // The turn shares of one step used to start the next step's solve, and stayed on the wheels
  // after the turn ended. A step of a steady skid turn now equals the first step of a drive
  // started at its pose (multi-pass off, so that the ruts behind do not differ).
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  const HeightGrid g = dem(300, 300, 0.05, [](double, double) { return 0.0; });
  for (const WheelModel model : {WheelModel::wong_reece, WheelModel::bekker}) {
    INFO(wheel_model_name(model));
    DriveOptions o;
    o.start_x = 7.5;
    o.start_y = 7.5;
    o.duration = 2.0;
    o.performance.model = model;
    o.performance.multipass = false;
    o.performance.speed = 0.05;
    o.skid_difference = 0.02;
    const DriveResult turn = simulate_drive(v, g, one_soil(g, s), {s}, o);
    REQUIRE(turn.status == DriveStatus::arrived);
    const DriveStep& st = turn.steps.back();
    DriveOptions again = o;
    again.start_x = st.x;
    again.start_y = st.y;
    again.heading = st.yaw;
    again.duration = o.dt;
    const DriveResult fresh = simulate_drive(v, g, one_soil(g, s), {s}, again);
    REQUIRE(fresh.steps.size() == 1);
    CHECK(fresh.steps[0].scrub_moment == Approx(st.scrub_moment).epsilon(1e-7));
    for (std::size_t k = 0; k < st.wheels.size(); ++k) {
      CHECK(fresh.steps[0].wheels[k].slip == Approx(st.wheels[k].slip).epsilon(1e-7));
      CHECK(fresh.steps[0].wheels[k].torque == Approx(st.wheels[k].torque).epsilon(1e-7));
    }
  }
}

TEST_CASE("downhill the wheels brake and draw no power: the vehicles do not regenerate") {
  // A 15 deg descent on MarsSim sand: the slope's pull W sin(15 deg) exceeds Curiosity's
  // resistance, so the Wong-Reece wheels brake (negative slip, negative mechanical power).
  // Their power goes to the brakes: the electrical power is the driving wheels' alone, here 0,
  // where it was negative (an energy gain the vehicle files cannot declare) before.
  const Vehicle v = curiosity();
  const Soil s = soil("marssim-sand");
  const double theta = 15.0 * kDeg;
  const HeightGrid g = dem(400, 200, 0.05, [&](double x, double) { return -std::tan(theta) * x; });
  DriveOptions o;
  o.start_x = 6.0;
  o.start_y = 5.0;
  o.distance = 3.0;
  o.performance.model = WheelModel::wong_reece;
  o.performance.equilibrium = Equilibrium::local;
  const DriveResult r = simulate_drive(v, g, one_soil(g, s), {s}, o);
  REQUIRE(r.status == DriveStatus::arrived);
  const DriveStep& last = r.steps.back();
  REQUIRE(last.pitch == Approx(-theta).epsilon(1e-3));
  double braking = 0.0;
  for (const DriveWheel& w : last.wheels) {
    CHECK(w.slip < 0.0);
    braking += w.power;
  }
  CHECK(braking < -10.0);  // the wheels absorb the descent's power
  for (const DriveStep& st : r.steps) {
    CHECK(st.power >= 0.0);
    double driving = 0.0;
    for (const DriveWheel& w : st.wheels)
      driving += std::max(0.0, w.power);
    CHECK(st.power == Approx(driving / o.performance.efficiency).margin(1e-12));
  }
  CHECK(r.energy >= 0.0);
}

TEST_CASE("the drive warns of the vehicle's derived and assumed values") {
  // Issue 34: the vehicle file's provenance says which values no source states; the drive
  // prints them as warnings, as it did the chassis's free-text assumptions.
  const Soil s = soil("marssim-sand");
  const HeightGrid g = dem(200, 200, 0.05, [](double, double) { return 0.0; });
  DriveOptions o;
  o.start_x = 5.0;
  o.start_y = 5.0;
  o.duration = 0.1;
  o.performance.model = WheelModel::bekker;
  const auto says = [](const DriveResult& r, const std::string& text) {
    return std::any_of(r.warnings.begin(), r.warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
  };
  const DriveResult c = simulate_drive(curiosity(), g, one_soil(g, s), {s}, o);
  REQUIRE(c.status == DriveStatus::arrived);
  CHECK(says(c, "chassis.rocker_pivot = 0 m is assumed: no source gives"));
  CHECK(says(c, "chassis.bogie_pivot = -0.55 m is assumed"));
  CHECK(says(c, "track width assumed: the overall width less a wheel width"));
  CHECK_FALSE(says(c, "wheels.diameter"));  // stated
  const Vehicle p = load_vehicle_file(kSource + "/vehicles/perseverance.yaml");
  const DriveResult r = simulate_drive(p, g, one_soil(g, s), {s}, o);
  REQUIRE(r.status == DriveStatus::arrived);
  CHECK(says(r, "chassis.bogie_pivot = -0.505 m is derived: m2020.urdf LEFT_BOGIE"));
  CHECK(says(r, "wheels.grousers.height is not given"));
  CHECK_FALSE(says(r, "track width assumed"));  // its wheel positions give it
}

TEST_CASE("a route whose end lies inside the rover's sharpest turn ends once it is passed") {
  // Curiosity, rigid, four-wheel steering at 25 deg: the sharpest turn has R = 3.51 m (the case
  // above). The route turns right at (10, 10) to end 1 m on, closer than that turn can reach:
  // chasing its end the rover would circle it until the step limit. It passes the end instead,
  // as an arrival when within the lookahead of it, else as a path stop, and either way soon.
  Vehicle v = curiosity();
  v.chassis.reset();
  v.steering = Steering{SteeringKind::four_wheel, 25.0 * kDeg, std::nullopt};
  const Soil s = soil("marssim-sand");
  const HeightGrid g = dem(400, 400, 0.05, [](double, double) { return 0.0; });
  for (const auto& [lookahead, arrives] : {std::pair{3.0, true}, {1.0, false}, {0.3, false}}) {
    INFO("lookahead " << lookahead);
    DriveOptions o;
    o.start_x = 5.0;
    o.start_y = 10.0;
    o.heading = 0.0;
    o.waypoints = {{10.0, 10.0}, {10.0, 9.0}};
    o.lookahead = lookahead;
    o.max_steps = 5000;  // 500 s: 50 m at 0.1 m/s, several circles of the end
    o.performance.model = WheelModel::bekker;
    const DriveResult r = simulate_drive(v, g, one_soil(g, s), {s}, o);
    INFO(r.reason);
    CHECK(r.duration < 200.0);
    // Measured: with a 3 m lookahead the rover turns early enough to reach the end; with 1 m and
    // 0.3 m it overshoots the corner and passes 1.53 m and 2.17 m from the end.
    CHECK((r.status == DriveStatus::arrived) == arrives);
    if (r.status == DriveStatus::arrived) {
      const DriveStep& last = r.steps.back();
      CHECK(std::hypot(last.x - 10.0, last.y - 9.0) <= lookahead + 0.1);
    } else {
      REQUIRE(r.status == DriveStatus::stuck);
      REQUIRE(r.stop);
      CHECK(r.stop->against == "path");
      CHECK_THAT(r.reason, Catch::Contains("turns too wide to reach the end of the route"));
    }
  }
}

TEST_CASE("the drive's JSON written in pieces is json::dump of its JSON value, byte for byte") {
  // Curiosity as shipped and with wheel motors (a motor_torque per wheel) on two soils, with
  // every step selection, and again with one value made NaN.
  const Soil sand = soil("marssim-sand");
  const Soil regolith = soil("lunar-regolith");
  const HeightGrid g = dem(240, 120, 0.05, [](double x, double y) {
    return 0.03 * std::sin(1.7 * x) + 0.02 * std::cos(2.3 * y) + 0.02 * x;
  });
  SoilMap map = one_soil(g, sand);
  map.soils.push_back(regolith.id);
  for (std::size_t r = 0; r < g.geometry.rows; ++r)
    for (std::size_t c = g.geometry.columns / 2; c < g.geometry.columns; ++c)
      map.cells[g.geometry.index(c, r)] = 1;
  for (const bool motor : {false, true}) {
    Vehicle v = curiosity();
    if (motor) v.wheels->motor = MotorEnvelope{300.0, 150.0, std::nullopt};
    const char* id = motor ? "curiosity with motors" : "curiosity";
    DriveOptions o;
    o.start_x = 3.0;
    o.start_y = 3.0;
    o.distance = 6.0;
    o.performance.model = WheelModel::bekker;
    DriveResult r = simulate_drive(v, g, map, {sand, regolith}, o);
    REQUIRE(r.steps.size() > 40);
    INFO(id << ": " << r.steps.size() << " steps");
    std::vector<StepSelection> selections(4);
    selections[1].kind = StepSelection::Kind::none;
    selections[1].text = "none";
    selections[2].kind = StepSelection::Kind::every_count;
    selections[2].count = 7;
    selections[2].text = "every:7";
    selections[3].kind = StepSelection::Kind::every_distance;
    selections[3].distance = 1.0;
    selections[3].text = "every:1 m";
    for (const StepSelection& s : selections) {
      INFO("steps " << s.text);
      const std::string tree = json::dump(drive_json(r, v, o, map, s));
      std::string pieces;
      std::size_t largest = 0;
      write_drive_json(r, v, o, map, s, [&](std::string_view part) {
        pieces += part;
        largest = std::max(largest, part.size());
      });
      CHECK(pieces == tree);
      CHECK(drive_json_text(r, v, o, map, s) == tree);
      CHECK(largest < (std::size_t{1} << 16) + 8192);  // 64 kB and at most one step more
    }
    CHECK_THAT(drive_json_text(r, v, o, map), Catch::Contains("\"soil\": \"lunar-regolith\""));
    CHECK(motor == (drive_json_text(r, v, o, map).find("\"motor_torque\": ") != std::string::npos));
    // A NaN anywhere: refused as json::dump refuses it, with nothing handed over.
    r.steps[r.steps.size() / 2].wheels[1].torque = std::nan("");
    CHECK_THROWS_AS(json::dump(drive_json(r, v, o, map)), InputError);
    bool handed = false;
    CHECK_THROWS_AS(write_drive_json(r, v, o, map, {}, [&](std::string_view) { handed = true; }),
                    InputError);
    CHECK_FALSE(handed);
  }
}
