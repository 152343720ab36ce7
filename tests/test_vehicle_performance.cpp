// Vehicle-level performance: loads, totals, operating point, maximum slope.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "fixtures.hpp"
#include "terramech/models/thrust.hpp"
#include "terramech/models/wong_reece.hpp"
#include "terramech/performance/vehicle_performance.hpp"

using namespace terramech;
using test_fixtures::akin_lrv;
using test_fixtures::dry_sand;
using test_fixtures::lunar_soil;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Vehicle rover(int count = 6, int per_rut = 3, double mass = 900.0) {
  Vehicle v;
  v.id = "rover";
  v.gravity = gravity::mars;
  v.body = "mars";
  v.mass = mass;
  v.locomotion = Locomotion::wheeled;
  v.wheels = WheelSet{count, 0.5, 0.4, count, {24, 0.0075}, per_rut, {}};
  return v;
}

// The closed-form model, which most checks here are about (the default is Wong-Reece).
PerformanceOptions bekker_options() {
  PerformanceOptions o;
  o.model = WheelModel::bekker;
  return o;
}

}  // namespace

TEST_CASE("the Apollo LRV's resistances agree with Akin's mobility analysis") {
  // D. L. Akin, ENAE 788X "Terramechanics 1" (University of Maryland), LRV example: compaction
  // resistance 113 N for four wheels, bulldozing 190 N for the two leading wheels, each wheel
  // evaluated on virgin soil (no multi-pass reduction). The slide's bulldozing uses a sinkage
  // of 0.0181 m where the closed form gives 0.0173 m (see test_bulldozing, which reproduces its
  // 95 N per wheel from its own sinkage within 2 %); from the closed-form sinkage the bulldozing
  // is 5 % lower, hence the 6 % tolerance on that figure.
  // Akin applies Bekker's bulldozing at every sinkage, as BulldozingOnset::full does.
  PerformanceOptions o = bekker_options();
  o.multipass = false;
  o.bulldozing = BulldozingOnset::full;
  const auto p = evaluate_vehicle(akin_lrv(), make_soil_model(lunar_soil(), gravity::moon), o);
  CHECK(p.totals.compaction_resistance == Approx(113.0).margin(0.5));
  CHECK(p.totals.bulldozing_resistance == Approx(190.0).epsilon(0.06));
  int leading = 0;
  for (const auto& e : p.elements)
    leading += e.bulldozing_resistance > 0.0 ? 1 : 0;
  CHECK(leading == 2);
}

TEST_CASE("totals are the sums over the elements") {
  const auto soil = make_soil_model(dry_sand(), gravity::mars);
  for (const double slope : {0.0, 10 * kDeg, 25 * kDeg}) {
    PerformanceOptions o = bekker_options();
    o.slope = slope;
    o.other_resistance_coefficient = 0.02;
    const auto p = evaluate_vehicle(rover(), soil, o);
    double rc = 0, rb = 0, rg = 0, ro = 0, h = 0, normal = 0;
    for (const auto& e : p.elements) {
      rc += e.compaction_resistance;
      rb += e.bulldozing_resistance;
      rg += e.gravitational_resistance;
      ro += e.other_resistance;
      h += e.soil_thrust;
      normal += e.normal_load;
    }
    CHECK(p.totals.compaction_resistance == Approx(rc).epsilon(1e-14));
    CHECK(p.totals.bulldozing_resistance == Approx(rb).epsilon(1e-14));
    CHECK(p.totals.soil_thrust == Approx(h).epsilon(1e-14));
    CHECK(rg == Approx(p.weight * std::sin(slope)).margin(1e-9));
    CHECK(ro == Approx(0.02 * p.weight * std::cos(slope)).epsilon(1e-13));
    CHECK(normal == Approx(p.weight * std::cos(slope)).epsilon(1e-14));
    CHECK(p.totals.drawbar_pull == Approx(h - rc - rb - rg - ro).margin(1e-9 * p.weight));
  }
}

TEST_CASE("drawbar pull falls as the slope rises") {
  const auto soil = make_soil_model(dry_sand(), gravity::mars);
  double previous = 1e300;
  double previous_max = 1e300;
  for (double deg = 0; deg <= 40; deg += 2) {
    PerformanceOptions o = bekker_options();
    o.slope = deg * kDeg;
    o.slip = 0.3;
    const auto p = evaluate_vehicle(rover(), soil, o);
    CHECK(p.totals.drawbar_pull < previous);
    CHECK(p.totals.max_drawbar_pull < previous_max);
    previous = p.totals.drawbar_pull;
    previous_max = p.totals.max_drawbar_pull;
  }
}

TEST_CASE("the operating-point slip reproduces the required thrust") {
  const auto soil = make_soil_model(lunar_soil(), gravity::mars);
  // Both equilibria on the LRV, and the common one on a six-wheel rocker-bogie layout, where the
  // leading wheels alone could not carry their bulldozing.
  struct Case {
    Equilibrium eq;
    Vehicle v;
    double slope_deg;
  };
  for (const auto& [eq, v, slope_deg] :
       {Case{Equilibrium::local, akin_lrv(), 0.0}, Case{Equilibrium::common, akin_lrv(), 5.0},
        Case{Equilibrium::common, rover(6, 3), 3.0}}) {
    INFO("slope " << slope_deg << " deg, " << v.wheels->count << " wheels");
    PerformanceOptions o = bekker_options();
    o.slope = slope_deg * kDeg;
    o.equilibrium = eq;
    const auto p = evaluate_vehicle(v, soil, o);
    REQUIRE(p.operating_point.feasible);
    double supplied = 0;
    for (const auto& e : p.elements) {
      if (!e.driven) continue;
      const double h = e.max_soil_thrust * janosi_hanamoto_factor(e.slip, e.thrust_length, 0.0178);
      CHECK(h == Approx(e.required_thrust).epsilon(1e-9));
      CHECK(e.soil_thrust == Approx(h).epsilon(1e-12));
      // The effective radius: the rim plus the grouser height (docs/models.md).
      CHECK(e.torque ==
            Approx(h * (0.5 * v.wheels->diameter + v.wheels->grousers.height)).epsilon(1e-12));
      if (eq == Equilibrium::common) CHECK(e.slip == p.operating_point.slip);
      supplied += h;
    }
    // At equilibrium the thrust balances every resistance: the vehicle's drawbar pull is zero.
    CHECK(p.totals.drawbar_pull == Approx(0.0).margin(1e-8 * p.weight));
    CHECK(supplied == Approx(p.totals.compaction_resistance + p.totals.bulldozing_resistance +
                             p.totals.gravitational_resistance)
                          .epsilon(1e-9));
    // Power: sum of H v / (1 - i); energy per metre = power / v.
    double power = 0;
    for (const auto& e : p.elements) {
      if (e.driven) power += e.soil_thrust * 0.1 / (1 - e.slip);
    }
    CHECK(p.operating_point.mechanical_power == Approx(power).epsilon(1e-12));
    CHECK(p.operating_point.energy_per_metre == Approx(power / 0.1).epsilon(1e-12));
  }
}

TEST_CASE("the maximum slope is where the drawbar pull at the slip limit crosses zero") {
  const auto soil = make_soil_model(dry_sand(), gravity::mars);
  PerformanceOptions o = bekker_options();
  const auto m = max_climbable_slope(rover(), soil, o);
  REQUIRE(m.level_ok);
  REQUIRE(m.bounded);
  REQUIRE(m.slope > 5 * kDeg);
  auto dp = [&](double slope) {
    PerformanceOptions q = o;
    q.slope = slope;
    return drawbar_pull_at_slip(rover(), soil, q, o.slip_limit);
  };
  const double w = 900 * gravity::mars;
  CHECK(std::abs(dp(m.slope)) < 1e-9 * w);
  CHECK(dp(m.slope - 0.5 * kDeg) > 0.0);
  CHECK(dp(m.slope + 0.5 * kDeg) < 0.0);
  // The report's max drawbar pull at that slope is the same zero.
  PerformanceOptions at = bekker_options();
  at.slope = m.slope;
  CHECK(std::abs(evaluate_vehicle(rover(), soil, at).totals.max_drawbar_pull) < 1e-9 * w);
}

TEST_CASE("a vehicle that cannot climb gets cannot climb and its shortfall, not numbers") {
  const auto soil = make_soil_model(dry_sand(), gravity::mars);
  PerformanceOptions o = bekker_options();
  o.slope = 45 * kDeg;
  o.equilibrium = Equilibrium::local;
  const auto p = evaluate_vehicle(rover(), soil, o);
  CHECK_FALSE(p.operating_point.feasible);
  CHECK(p.operating_point.reason.find("cannot climb") == 0);
  // The shortfall is the pull missing at the slip limit, the same limit that decides
  // feasibility and the maximum slope.
  double shortfall = 0;
  for (const auto& e : p.elements) {
    const double at_limit =
        e.max_soil_thrust * janosi_hanamoto_factor(o.slip_limit, e.thrust_length, 0.01);
    shortfall += std::max(0.0, e.required_thrust - at_limit);
  }
  CHECK(p.operating_point.shortfall == Approx(shortfall).epsilon(1e-12));
  CHECK(p.operating_point.shortfall > 0.0);
  CHECK(p.operating_point.mechanical_power == 0.0);
  // With a common slip the shortfall is the total resistance less the thrust at the limit.
  o.equilibrium = Equilibrium::common;
  const auto c = evaluate_vehicle(rover(), soil, o);
  CHECK_FALSE(c.operating_point.feasible);
  double capacity = 0;
  for (const auto& e : c.elements) {
    capacity += e.max_soil_thrust * janosi_hanamoto_factor(o.slip_limit, e.thrust_length, 0.01);
  }
  const double resistance = c.totals.compaction_resistance + c.totals.bulldozing_resistance +
                            c.totals.gravitational_resistance;
  CHECK(c.operating_point.shortfall == Approx(resistance - capacity).epsilon(1e-12));
}

TEST_CASE("a vehicle whose wheels sink to their radius is immobilised") {
  Vehicle v = rover();
  v.wheels->diameter = 0.08;
  v.wheels->width = 0.02;
  v.mass = 5000;
  const auto p = evaluate_vehicle(v, make_soil_model(dry_sand(), gravity::mars), bekker_options());
  CHECK(p.immobilised);
  CHECK_FALSE(p.valid);
  CHECK_FALSE(p.operating_point.feasible);
  CHECK(p.operating_point.reason.find("immobilised") == 0);
}

TEST_CASE("following wheels only deepen the rut, and can be switched off") {
  const auto soil = make_soil_model(dry_sand(), gravity::mars);
  PerformanceOptions on = bekker_options();
  on.bulldozing = BulldozingOnset::full;  // so that the leading wheels' bulldozing shows
  const auto with = evaluate_vehicle(rover(), soil, on);
  PerformanceOptions off = on;
  off.multipass = false;
  const auto without = evaluate_vehicle(rover(), soil, off);
  // Equal loads: the wheels behind the leading one add no compaction (Bekker's rut model).
  for (const auto& e : with.elements) {
    if (e.axle == 0) {
      CHECK(e.compaction_resistance > 0.0);
      CHECK(e.bulldozing_resistance > 0.0);
    } else {
      CHECK(e.compaction_resistance == 0.0);
      CHECK(e.bulldozing_resistance == 0.0);
    }
  }
  CHECK(without.totals.compaction_resistance ==
        Approx(3 * with.totals.compaction_resistance).epsilon(1e-12));
  CHECK(without.totals.bulldozing_resistance == with.totals.bulldozing_resistance);
}

TEST_CASE("with wheelbase and CG height the axle loads follow the moment balance") {
  Vehicle v = rover(4, 2);
  v.geometry.wheelbase = 2.0;
  v.geometry.cg_height = 0.8;
  PerformanceOptions o = bekker_options();
  o.slope = 20 * kDeg;
  const auto p = evaluate_vehicle(v, make_soil_model(dry_sand(), gravity::mars), o);
  const double w = p.weight;
  // Statics of a two-axle vehicle with the CG midway: N_front = W cos/2 - W sin h / L.
  const double front = w * std::cos(o.slope) / 2 - w * std::sin(o.slope) * 0.8 / 2.0;
  for (const auto& e : p.elements) {
    const double axle = e.axle == 0 ? front : w * std::cos(o.slope) - front;
    CHECK(e.normal_load == Approx(axle / 2).epsilon(1e-13));
  }
}

TEST_CASE("tracked and legged vehicles are evaluated") {
  const auto soil = make_soil_model(dry_sand(), gravity::earth);
  Vehicle t;
  t.mass = 10400;
  t.locomotion = Locomotion::tracked;
  t.tracks = TrackSet{2, 2.67, 0.38, {}};
  const auto pt = evaluate_vehicle(t, soil, {});
  CHECK(pt.elements.size() == 2);
  CHECK(pt.operating_point.feasible);
  CHECK_FALSE(pt.operating_point.torque_per_driven_wheel.has_value());
  Vehicle l;
  l.mass = 22;
  l.locomotion = Locomotion::legged;
  l.legs = LegSet{4, 2, 0.118, std::nullopt, std::nullopt, 0.3};
  const auto pl = evaluate_vehicle(l, soil, {});
  CHECK(pl.elements.size() == 2);
  CHECK(pl.elements[0].normal_load == Approx(22 * gravity::earth / 2));
  CHECK(pl.operating_point.feasible);
}

TEST_CASE("options out of range are errors naming the field") {
  PerformanceOptions o = bekker_options();
  o.efficiency = 1.5;
  CHECK_THROWS_WITH(evaluate_vehicle(rover(), dry_sand(), o),
                    Catch::Matchers::Contains("efficiency must be in [0.001, 1], got 1.5"));
  o = bekker_options();
  o.slip_limit = 1.0;
  CHECK_THROWS_WITH(evaluate_vehicle(rover(), dry_sand(), o),
                    Catch::Matchers::Contains("slip_limit must be in (0, 1)"));
}

TEST_CASE("with Wong-Reece wheels the operating point balances the stress-integral forces") {
  Vehicle v = rover();
  v.wheels->driven = 4;  // the front axle is towed
  const auto soil = make_soil_model(lunar_soil(), gravity::mars);
  PerformanceOptions o = bekker_options();
  o.model = WheelModel::wong_reece;
  o.slope = 2 * kDeg;
  const auto p = evaluate_vehicle(v, soil, o);
  REQUIRE(p.operating_point.feasible);
  double dp = 0.0;
  for (const auto& e : p.elements) {
    dp += e.drawbar_pull;
    if (e.driven) {
      CHECK(e.slip == p.operating_point.slip);
      // Each driven wheel's figures are the single-wheel model's at its load and slip.
      const auto single =
          evaluate_wong_reece_wheel(soil.wong_reece, 0.5, 0.4, {24, 0.0075}, e.normal_load, e.slip);
      CHECK(e.drawbar_pull == Approx(single.forces.drawbar_pull).epsilon(1e-12));
      CHECK(e.torque == Approx(single.forces.torque).epsilon(1e-12));
    } else {
      CHECK_FALSE(e.has_torque);
    }
  }
  // Equilibrium: the wheels' drawbar pulls carry the slope.
  CHECK(dp == Approx(p.totals.gravitational_resistance).epsilon(1e-8));
  CHECK(p.totals.drawbar_pull == Approx(0.0).margin(1e-8 * p.weight));
  // The maximum slope is where the best pull at or below the slip limit vanishes: no slip up to
  // the limit gives a positive pull there.
  const auto m = max_climbable_slope(v, soil, o);
  REQUIRE(m.level_ok);
  PerformanceOptions at = o;
  at.slope = m.slope;
  CHECK(std::abs(operating_margin(v, soil, at)) < 1e-6 * p.weight);
  for (double i = 0.0; i <= o.slip_limit; i += 0.05) {
    CHECK(drawbar_pull_at_slip(v, soil, at, i) < 1e-6 * p.weight);
  }
  // A wheel model: tracks keep their Bekker model under it.
  Vehicle t;
  t.locomotion = Locomotion::tracked;
  t.mass = 1000;
  t.tracks = TrackSet{2, 2.0, 0.3, {}};
  PerformanceOptions closed = o;
  closed.model = WheelModel::bekker;
  CHECK(evaluate_vehicle(t, soil, o).totals.drawbar_pull ==
        evaluate_vehicle(t, soil, closed).totals.drawbar_pull);
  CHECK(effective_model(t, o) == WheelModel::bekker);
}

TEST_CASE("warnings off: no text, and every figure and flag exactly as with them") {
  // Apollo LRV on lunar regolith (no cg_height: the load-split warning) and on a soft soil.
  for (const double phi : {35.0, 5.0}) {
    Soil soil = test_fixtures::lunar_soil();
    soil.shear.friction_angle = phi * std::numbers::pi / 180.0;
    const Vehicle v = test_fixtures::akin_lrv();
    for (const double slope_deg : {0.0, 10.0, 25.0}) {
      for (const WheelModel model : {WheelModel::bekker, WheelModel::wong_reece}) {
        PerformanceOptions on;
        on.slope = slope_deg * std::numbers::pi / 180.0;
        on.model = model;
        PerformanceOptions off = on;
        off.warnings = false;
        const auto a = evaluate_vehicle(v, soil, on);
        const auto b = evaluate_vehicle(v, soil, off);
        INFO("phi " << phi << " slope " << slope_deg << " model " << wheel_model_name(model));
        CHECK_FALSE(a.warnings.empty());
        CHECK(b.warnings.empty());
        CHECK(a.valid == b.valid);
        CHECK(a.immobilised == b.immobilised);
        CHECK(a.operating_point.feasible == b.operating_point.feasible);
        CHECK(a.operating_point.slip == b.operating_point.slip);
        CHECK(a.operating_point.electrical_power == b.operating_point.electrical_power);
        CHECK(a.totals.drawbar_pull == b.totals.drawbar_pull);
        CHECK(a.totals.max_drawbar_pull == b.totals.max_drawbar_pull);
        REQUIRE(a.elements.size() == b.elements.size());
        for (std::size_t k = 0; k < a.elements.size(); ++k) {
          CHECK(a.elements[k].sinkage == b.elements[k].sinkage);
          CHECK(a.elements[k].soil_thrust == b.elements[k].soil_thrust);
          CHECK(a.elements[k].required_thrust == b.elements[k].required_thrust);
        }
      }
    }
  }
}

TEST_CASE("the common slip balances the pull to round-off, and is where the pull crosses zero") {
  // Newton's root against the definition: the net pull at the common slip is zero to round-off
  // of the forces, and negative just below it.
  const Vehicle v = akin_lrv();
  for (const double phi : {20.0, 35.0}) {
    Soil soil = lunar_soil();
    soil.shear.friction_angle = phi * std::numbers::pi / 180.0;
    for (const double slope_deg : {0.0, 5.0, 10.0, 15.0}) {
      PerformanceOptions o;
      o.model = WheelModel::bekker;
      o.slope = slope_deg * std::numbers::pi / 180.0;
      const auto p = evaluate_vehicle(v, soil, o);
      if (!p.operating_point.common_slip_feasible) continue;
      INFO("phi " << phi << " slope " << slope_deg);
      const double i = p.operating_point.common_slip;
      PerformanceOptions at = o;
      at.slip = i;
      CHECK(std::abs(evaluate_vehicle(v, soil, at).totals.drawbar_pull) < 1e-9 * p.weight);
      at.slip = i * (1 - 1e-9);
      CHECK(evaluate_vehicle(v, soil, at).totals.drawbar_pull < 0.0);
    }
  }
}
