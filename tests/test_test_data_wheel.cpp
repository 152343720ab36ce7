// Test data as a wheel model (issue 12 part 1; docs/models.md "Test data as a wheel model"):
// PCHIP against Boost.Math's pchip (the same Fritsch-Butland derivatives), the measured values
// returned exactly at measured points (Ding et al. 2011, Fig. 9, tests/data/ding2011-smooth.csv),
// shape preservation, interpolation across loads against a known smooth truth, and a vehicle
// on tests generated from the Wong-Reece wheel reproducing the Wong-Reece vehicle.
#include <catch2/catch.hpp>

#include <cmath>
using std::isnan;  // Boost 1.74's pchip calls isnan unqualified
#include <boost/math/interpolators/pchip.hpp>
#include <numbers>
#include <random>

#include "terramech/error.hpp"
#include "terramech/models/soil_model.hpp"
#include "terramech/models/test_data_wheel.hpp"
#include "terramech/models/wong_reece.hpp"
#include "terramech/numerics/pchip.hpp"
#include "terramech/performance/vehicle_performance.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

using namespace terramech;

namespace {

const std::string kSource = TERRAMECH_SOURCE_DIR;
constexpr double kDeg = std::numbers::pi / 180.0;

WheelTestPoint point(double load, double slip, double dp, std::optional<double> torque = {},
                     std::optional<double> sinkage = {}, int pass = 1) {
  WheelTestPoint p;
  p.diameter = 0.5;
  p.width = 0.4;
  p.load = load;
  p.slip = slip;
  p.pass = pass;
  p.drawbar_pull = dp;
  p.torque = torque;
  p.sinkage = sinkage;
  return p;
}

}  // namespace

TEST_CASE("pchip: the derivatives and values of Boost.Math's pchip") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x{0.0}, y{u(rng)};
    for (int k = 1; k < 9; ++k) {
      x.push_back(x.back() + 0.05 + u(rng));
      y.push_back(u(rng) * 10.0 - 5.0);
    }
    const PchipCurve mine(x, y);
    auto bx = x, by = y;
    const boost::math::interpolators::pchip<std::vector<double>> boost(std::move(bx),
                                                                       std::move(by));
    for (int k = 0; k <= 200; ++k) {
      const double t = k == 200 ? x.back() : x.front() + (x.back() - x.front()) * k / 200.0;
      CHECK(mine(t) == Approx(boost(t)).margin(1e-12));
    }
  }
}

TEST_CASE("pchip: monotone data stay monotone, a peak is not overshot, nodes are exact") {
  const std::vector<double> x{0.0, 0.1, 0.2, 0.3, 0.5, 0.8};
  const std::vector<double> rising{-5.0, 10.0, 14.0, 15.0, 15.0, 15.5};
  const PchipCurve c(x, rising);
  double last = -1e9;
  for (int k = 0; k <= 800; ++k) {
    const double v = c(0.001 * k);
    CHECK(v >= last - 1e-12);
    CHECK(v <= 15.5);
    last = v;
  }
  for (std::size_t k = 0; k < x.size(); ++k)
    CHECK(c(x[k]) == rising[k]);
  const PchipCurve peak({0.0, 0.2, 0.4, 0.6}, {0.0, 10.0, 8.0, 5.0});
  for (int k = 0; k <= 600; ++k)
    CHECK(peak(0.001 * k) <= 10.0);
  // Three nodes (Boost needs four): the two-node case is the straight line.
  const PchipCurve line({0.0, 1.0}, {2.0, 4.0});
  CHECK(line(0.25) == Approx(2.5).epsilon(1e-15));
}

TEST_CASE("pchip: the shared Hermite weights give hermite() to the bit") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 20000; ++k) {
    const double x0 = u(rng), x1 = x0 + 0.01 + std::fabs(u(rng));
    const double t = k % 50 == 0 ? x0 : x0 + (x1 - x0) * (0.5 + u(rng) / 6.0);
    const double y0 = u(rng), y1 = u(rng), m0 = u(rng), m1 = u(rng);
    const PchipCurve c({x0, x1}, {y0, y1});
    const HermiteWeights w = hermite_weights(t, x0, x1);
    REQUIRE(c.on_interval(0, w) == c.on_interval(0, t));
    const double by_weights = w.y0 * y0 + w.m0 * m0 + w.y1 * y1 + w.m1 * m1;
    if (t != x0) REQUIRE(by_weights == hermite(t, x0, x1, y0, y1, m0, m1));
  }
}

TEST_CASE("test data: the towed values kept per curve are the look-up at zero slip") {
  // at_zero_slip against at(q, load, 0), to the bit, over the loads of the shipped generated
  // Curiosity tests (shared slips) and Ding et al. 2011 (not shared), inside, at and beyond the
  // tested loads. (The slip located once, at(q, load, locate(slip)), is what at(q, load, slip)
  // runs; its Hermite weights are checked against hermite() above.)
  for (const char* file :
       {"/examples/test-data/curiosity-wheel-generated.csv", "/tests/data/ding2011-smooth.csv"}) {
    const auto w = load_test_data_wheel(kSource + file);
    const WheelTable& t = w->table;
    INFO(file);
    for (const WheelQuantity q :
         {WheelQuantity::drawbar_pull, WheelQuantity::torque, WheelQuantity::sinkage}) {
      if (!t.has(q)) continue;
      const std::vector<double> loads = t.loads(q);
      for (double load = 0.5 * loads.front(); load <= 1.5 * loads.back();
           load += 0.037 * loads.back()) {
        for (const double l : {load, loads.front(), loads.back()}) {
          const WheelTableValue zero = t.at(q, l, 0.0);
          const WheelTableValue kept = t.at_zero_slip(q, l);
          REQUIRE(zero.in_range == kept.in_range);
          if (zero.in_range) {
            REQUIRE(zero.value == kept.value);
            REQUIRE(zero.load_extrapolated == kept.load_extrapolated);
          }
        }
      }
    }
  }
}

TEST_CASE("test data: at every measured point of Ding et al. 2011 the measured values") {
  const auto w = load_test_data_wheel(kSource + "/tests/data/ding2011-smooth.csv");
  const auto tests = load_wheel_tests(kSource + "/tests/data/ding2011-smooth.csv");
  for (const auto& p : tests.points) {
    const TestDataPoint r = evaluate_test_data_wheel(*w, p.load, p.slip);
    REQUIRE(r.in_range);
    CHECK(r.drawbar_pull == *p.drawbar_pull);
    CHECK(r.torque == *p.torque);
    CHECK(r.sinkage == *p.sinkage);
    CHECK_FALSE(r.torque_estimated);
    CHECK_FALSE(r.load_extrapolated);
  }
  // Outside the tested slips there is no value.
  CHECK_FALSE(evaluate_test_data_wheel(*w, 80.0, 0.7).in_range);
  const auto range = test_data_slip_range(*w, 80.0);
  CHECK(range[0] == 0.0);
  CHECK(range[1] == 0.6);
}

TEST_CASE("test data: the torque rule, chosen against Ding et al. 2011's measured torques") {
  // Ding et al. 2011, Fig. 9 (tests/data/ding2011-smooth.csv): the smooth wheel's torque at
  // slips 0.1-0.6 is 3.0-5.3 N m, digitised to about +/- 0.2 N m. With the torque column left
  // out, the rule T = r_e (DP(i) + R0 z(i)/z(0)) (the towed resistance grown with the measured
  // sinkage) gives an rmse of 0.39 N m; the towed resistance alone, T = r_e (DP(i) - DP(0)),
  // 1.35 N m, 8-36 % low (docs/models.md, "Test data as a wheel model").
  const auto tests = load_wheel_tests(kSource + "/tests/data/ding2011-smooth.csv");
  WheelTests no_torque = tests;
  WheelTests dp_only = tests;
  for (auto& p : no_torque.points)
    p.torque.reset();
  for (auto& p : dp_only.points) {
    p.torque.reset();
    p.sinkage.reset();
  }
  const TestDataWheel grown = make_test_data_wheel(no_torque);
  const TestDataWheel towed = make_test_data_wheel(dp_only);
  double grown_sq = 0.0, towed_sq = 0.0;
  int n = 0;
  for (const auto& p : tests.points) {
    if (p.slip == 0.0) continue;
    const TestDataPoint a = evaluate_test_data_wheel(grown, p.load, p.slip);
    const TestDataPoint b = evaluate_test_data_wheel(towed, p.load, p.slip);
    REQUIRE(a.torque_estimated);
    REQUIRE(a.resistance_from_sinkage);
    REQUIRE_FALSE(b.resistance_from_sinkage);
    CHECK(b.torque < *p.torque);  // the towed resistance alone is low at every slip
    grown_sq += (a.torque - *p.torque) * (a.torque - *p.torque);
    towed_sq += (b.torque - *p.torque) * (b.torque - *p.torque);
    ++n;
  }
  REQUIRE(n == 5);
  CHECK(std::sqrt(grown_sq / n) < 0.42);
  CHECK(std::sqrt(towed_sq / n) > 1.2);
}

TEST_CASE("test data: across loads PCHIP follows a smooth truth and is exact at tested loads") {
  // Truth: DP = W (0.5 (1 - exp(-i / 0.1)) - 0.1), sinkage = 1e-4 W^(2/3) (1 + i): linear in W,
  // so PCHIP across loads (which reproduces straight lines) must return it to rounding where
  // the slip is a node, and to the slip interpolation error between slip nodes.
  const auto dp = [](double w, double i) { return w * (0.5 * (1 - std::exp(-i / 0.1)) - 0.1); };
  WheelTests t;
  t.origin = "truth";
  int line = 2;
  for (const double w : {100.0, 200.0, 350.0, 500.0}) {
    for (int k = 0; k <= 32; ++k) {
      const double i = 0.025 * k;
      auto p = point(w, i, dp(w, i), {}, 1e-4 * std::cbrt(w * w) * (1 + i));
      p.line = line++;
      t.points.push_back(p);
    }
  }
  const TestDataWheel wheel = make_test_data_wheel(t);
  for (const double w : {120.0, 275.0, 480.0}) {
    for (int k = 0; k <= 32; ++k) {
      const double i = 0.025 * k;
      CHECK(evaluate_test_data_wheel(wheel, w, i).drawbar_pull ==
            Approx(dp(w, i)).margin(1e-9 * w));
    }
    // Between slip nodes (every 0.025, where the truth's 0.1 slip constant bends it most):
    // within 1 % of the largest pull.
    for (int k = 0; k < 80; ++k) {
      const double i = 0.01 * k + 0.005;
      CHECK(evaluate_test_data_wheel(wheel, w, i).drawbar_pull ==
            Approx(dp(w, i)).margin(0.01 * 0.4 * w));
    }
  }
  // A tested load returns its curve exactly; outside the tested loads the nearest curve scales.
  CHECK(evaluate_test_data_wheel(wheel, 200.0, 0.35).drawbar_pull == dp(200.0, 0.35));
  const auto above = evaluate_test_data_wheel(wheel, 1000.0, 0.35);
  CHECK(above.load_extrapolated);
  CHECK(above.drawbar_pull == Approx(2.0 * dp(500.0, 0.35)).epsilon(1e-12));
  CHECK(
      above.sinkage ==
      Approx(evaluate_test_data_wheel(wheel, 500.0, 0.35).sinkage * std::cbrt(4.0)).epsilon(1e-12));
  // Without a measured torque: T = (D/2) (DP(i) + R), the towed resistance R0 = -DP(0) grown
  // with the measured sinkage, R = R0 z(i)/z(0).
  const auto r = evaluate_test_data_wheel(wheel, 350.0, 0.4);
  const auto towed = evaluate_test_data_wheel(wheel, 350.0, 0.0);
  CHECK(r.torque_estimated);
  CHECK(r.resistance_from_sinkage);
  CHECK(r.towed_resistance == -dp(350.0, 0.0));
  // The truth's sinkage grows as 1 + i: 1.4 times at slip 0.4 (PCHIP returns a straight line).
  CHECK(r.resistance == Approx(-dp(350.0, 0.0) * 1.4).epsilon(1e-12));
  CHECK(r.torque == Approx(0.25 * (dp(350.0, 0.4) + r.resistance)).epsilon(1e-12));
  CHECK(towed.torque == Approx(0.0).margin(1e-12));
  // Load-monotone data give a load-monotone interpolant.
  double last = -1e9;
  for (int k = 0; k <= 100; ++k) {
    const double v = evaluate_test_data_wheel(wheel, 100.0 + 4.0 * k, 0.3).drawbar_pull;
    CHECK(v >= last);
    last = v;
  }
}

TEST_CASE("test data: the pass number selects its curve") {
  WheelTests t;
  t.origin = "passes";
  for (const double i : {0.0, 0.2, 0.4, 0.6}) {
    t.points.push_back(point(300.0, i, 100.0 * i - 20.0, {}, {}, 1));
    t.points.push_back(point(300.0, i, 100.0 * i - 5.0, {}, {}, 2));
  }
  const TestDataWheel w = make_test_data_wheel(t);
  CHECK(evaluate_test_data_wheel(w, 300.0, 0.4, 1).drawbar_pull == Approx(20.0));
  CHECK(evaluate_test_data_wheel(w, 300.0, 0.4, 2).drawbar_pull == Approx(35.0));
  CHECK(evaluate_test_data_wheel(w, 300.0, 0.4, 3).drawbar_pull == Approx(35.0));  // from pass 2
  CHECK(w.table.pass_used(WheelQuantity::drawbar_pull, 3) == 2);
}

TEST_CASE("test data: files that cannot be a wheel model are refused, naming the line") {
  WheelTests t;
  t.origin = "bad.csv";
  auto a = point(300.0, 0.1, 10.0);
  a.line = 2;
  auto b = point(300.0, 0.1, 12.0);
  b.line = 3;
  t.points = {a, b};
  CHECK_THROWS_WITH(make_test_data_wheel(t), Catch::Contains("bad.csv: lines 2 and 3") &&
                                                 Catch::Contains("two drawbar_pull values"));
  t.points = {a};
  CHECK_THROWS_WITH(make_test_data_wheel(t), Catch::Contains("one slip only"));
  auto c = point(300.0, 0.3, 20.0);
  c.diameter = 0.6;
  c.line = 4;
  t.points = {a, c};
  CHECK_THROWS_WITH(make_test_data_wheel(t), Catch::Contains("line 4: a second wheel geometry"));
  // A vehicle whose wheel differs from the tested one.
  Vehicle v = load_vehicle_file(kSource + "/vehicles/curiosity.yaml");
  const auto ding = load_test_data_wheel(kSource + "/tests/data/ding2011-smooth.csv");
  CHECK_THROWS_WITH(check_test_data_geometry(*ding, *v.wheels, v.id),
                    Catch::Contains("is not the wheel of vehicle \"curiosity\""));
}

namespace {

// Curiosity's wheel on MarsSim sand "tested" by the Wong-Reece model at four loads.
TestDataWheel tests_from_wong_reece(const Vehicle& v, const Soil& soil) {
  const WongReeceSoil wr = make_wong_reece_soil(soil, v.gravity);
  WheelTests t;
  t.origin = "wong-reece-generated";
  for (const double load : {250.0, 400.0, 550.0, 700.0, 850.0}) {
    for (int k = -10; k <= 40; ++k) {
      const double i = 0.02 * k;
      const auto r = evaluate_wong_reece_wheel(wr, v.wheels->diameter, v.wheels->width,
                                               v.wheels->grousers, load, i);
      WheelTestPoint p;
      p.diameter = v.wheels->diameter;
      p.width = v.wheels->width;
      p.grouser_count = v.wheels->grousers.count;
      p.grouser_height = v.wheels->grousers.height;
      p.gravity = v.gravity;
      p.load = load;
      p.slip = i;
      p.drawbar_pull = r.forces.drawbar_pull;
      p.torque = r.forces.torque;
      p.sinkage = r.sinkage;
      t.points.push_back(p);
    }
  }
  return make_test_data_wheel(t);
}

}  // namespace

TEST_CASE("test data: a vehicle on tests of the Wong-Reece wheel is the Wong-Reece vehicle") {
  const Vehicle v = load_vehicle_file(kSource + "/vehicles/curiosity.yaml");
  const Soil soil = load_soil_file(kSource + "/soils/marssim-sand.yaml");
  const auto data = std::make_shared<const TestDataWheel>(tests_from_wong_reece(v, soil));
  for (const double slope : {0.0, 10.0, 20.0}) {
    for (const Equilibrium eq : {Equilibrium::common, Equilibrium::local}) {
      PerformanceOptions wr;
      wr.model = WheelModel::wong_reece;
      wr.slope = slope * kDeg;
      wr.equilibrium = eq;
      wr.slip_limit = 0.78;
      PerformanceOptions td = wr;
      td.model = WheelModel::test_data;
      td.test_data = data;
      td.multipass = false;  // every wheel on the virgin-soil curve, as Wong-Reece has it
      const auto a = evaluate_vehicle(v, soil, wr);
      const auto b = evaluate_vehicle(v, soil, td);
      INFO("slope " << slope << ", local " << (eq == Equilibrium::local));
      REQUIRE(a.operating_point.feasible == b.operating_point.feasible);
      // The interpolation error of a curve tabulated every 0.02 of slip and 150 N of load.
      CHECK(b.operating_point.slip == Approx(a.operating_point.slip).epsilon(0.01).margin(2e-3));
      CHECK(*b.operating_point.torque_per_driven_wheel ==
            Approx(*a.operating_point.torque_per_driven_wheel).epsilon(0.01));
      CHECK(b.operating_point.electrical_power ==
            Approx(a.operating_point.electrical_power).epsilon(0.01));
      for (std::size_t k = 0; k < a.elements.size(); ++k) {
        CHECK(b.elements[k].sinkage == Approx(a.elements[k].sinkage).epsilon(0.01));
      }
    }
  }
  PerformanceOptions wr;
  wr.model = WheelModel::wong_reece;
  wr.slip_limit = 0.78;
  PerformanceOptions td = wr;
  td.model = WheelModel::test_data;
  td.test_data = data;
  td.multipass = false;
  const double a = max_climbable_slope(v, make_soil_model(soil, v.gravity), wr).slope / kDeg;
  const double b = max_climbable_slope(v, make_soil_model(soil, v.gravity), td).slope / kDeg;
  CHECK(b == Approx(a).margin(0.1));
}

TEST_CASE("test data: a forced slip outside the tested slips is refused") {
  const Vehicle v = load_vehicle_file(kSource + "/vehicles/curiosity.yaml");
  const Soil soil = load_soil_file(kSource + "/soils/marssim-sand.yaml");
  PerformanceOptions td;
  td.model = WheelModel::test_data;
  td.test_data = std::make_shared<const TestDataWheel>(tests_from_wong_reece(v, soil));
  td.slip = 0.9;
  CHECK_THROWS_WITH(evaluate_vehicle(v, soil, td), Catch::Contains("outside the tested slips"));
  td.test_data.reset();
  td.slip.reset();
  CHECK_THROWS_WITH(evaluate_vehicle(v, soil, td), Catch::Contains("needs its test data"));
}
