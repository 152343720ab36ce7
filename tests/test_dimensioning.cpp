// Dimensioning from RPAT's test cases (seed 000, section 4.2, Table 2): each slope case's
// figures are the report's operating point on that slope, the worst case plus the factors and
// the margin is the design value, and case files are read strictly.
#include <catch2/catch.hpp>

#include <numbers>

#include "support.hpp"
#include "terramech/error.hpp"
#include "terramech/soil/soil_file.hpp"
#include "terramech/traverse/dimensioning.hpp"
#include "terramech/vehicle/vehicle_file.hpp"

using namespace terramech;

namespace {

const std::string kSource = TERRAMECH_SOURCE_DIR;
constexpr double kDeg = std::numbers::pi / 180.0;

DriveOptions bekker_drive() {
  DriveOptions o;
  o.performance.speed = 0.05;
  o.distance = 1.0;
  o.performance.model = WheelModel::bekker;
  o.performance.equilibrium = Equilibrium::local;
  return o;
}

}  // namespace

TEST_CASE("RPAT's cases: each slope case is the report's operating point on that slope") {
  const Vehicle v = load_vehicle_file(kSource + "/vehicles/curiosity.yaml");
  const Soil s = load_soil_file(kSource + "/soils/marssim-sand.yaml");
  const auto cases = rpat_cases(v);
  REQUIRE(cases.size() == 5);
  CHECK(cases[1].slope == Approx(15 * kDeg));
  CHECK(cases[2].slope == Approx(21 * kDeg));
  CHECK(cases[3].step_height == Approx(0.3 * v.wheels->diameter));
  const DriveOptions o = bekker_drive();
  const DimensioningFactors factors;
  const Dimensioning d = dimension(v, s, cases, factors, o);
  REQUIRE(d.all_arrived);
  for (std::size_t i = 0; i < 3; ++i) {
    INFO(cases[i].name);
    PerformanceOptions p = o.performance;
    p.slope = cases[i].slope;
    const VehiclePerformance r = evaluate_vehicle(v, s, p);
    REQUIRE(r.operating_point.feasible);
    const CaseFigures& c = d.cases[i];
    CHECK(c.mean_torque == Approx(*r.operating_point.torque_per_driven_wheel).epsilon(0.01));
    CHECK(c.max_torque == Approx(*r.operating_point.torque_per_driven_wheel).epsilon(0.01));
    CHECK(c.mean_power == Approx(r.operating_point.electrical_power).epsilon(0.01));
    CHECK(c.specific_energy == Approx(r.operating_point.energy_per_metre).epsilon(0.01));
    CHECK(c.slip == Approx(r.operating_point.slip).epsilon(0.01));
  }
  // The steps: the torque peaks above the level case's, the mean stays near it.
  CHECK(d.cases[3].max_torque > 2.0 * d.cases[0].max_torque);
  CHECK(d.cases[3].mean_torque < 2.0 * d.cases[0].mean_torque);
  // Worst case plus RPAT's factors (25, 2, 5, 2, 2 %) plus the 15 % margin.
  const std::array<double, 5> f{0.25, 0.02, 0.05, 0.02, 0.02};
  for (std::size_t k = 0; k < 5; ++k) {
    double worst = 0;
    for (const CaseFigures& c : d.cases) {
      const std::array<double, 5> x{c.max_torque, c.mean_torque, c.mean_power, c.specific_energy,
                                    c.slip};
      worst = std::max(worst, x[k]);
    }
    CHECK(d.worst[k] == worst);
    CHECK(d.design[k] == Approx(worst * (1 + f[k] + 0.15)).epsilon(1e-12));
  }
}

TEST_CASE("case files are read strictly, their factors replace RPAT's") {
  test_support::TempDir dir;
  const auto good = dir.write("cases.yaml",
                              "cases:\n"
                              "  - {name: flat, distance: 2 m}\n"
                              "  - {name: ramp, slope: 10 deg}\n"
                              "  - {name: kerb, step: two-side, step_height: 8 cm}\n"
                              "factors: {max_torque: 30 %, margin: 0.1}\n");
  std::vector<DimensioningCase> cases;
  DimensioningFactors factors;
  read_dimensioning_cases(good, cases, factors);
  REQUIRE(cases.size() == 3);
  CHECK(cases[0].distance == 2.0);
  CHECK(cases[1].slope == Approx(10 * kDeg));
  CHECK(cases[2].step == DimensioningCase::Step::two_side);
  CHECK(cases[2].step_height == Approx(0.08));
  CHECK(factors.max_torque == Approx(0.3));
  CHECK(factors.margin == Approx(0.1));
  CHECK(factors.mean_power == Approx(0.05));
  const auto bad = [&](const std::string& text) {
    const auto p = dir.write("bad.yaml", text);
    try {
      read_dimensioning_cases(p, cases, factors);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(bad("cases: []\n"), Catch::Contains("non-empty list"));
  CHECK_THAT(bad("cases:\n  - {name: a, slope: 10}\n"), Catch::Contains("slope"));
  CHECK_THAT(bad("cases:\n  - {name: a, step: middle, step_height: 1 cm}\n"),
             Catch::Contains("two-side or one-side"));
  CHECK_THAT(bad("cases:\n  - {name: a, step: one-side}\n"), Catch::Contains("step_height"));
  CHECK_THAT(bad("cases:\n  - {name: a, slop: 5 deg}\n"), Catch::Contains("bad.yaml:2"));
  CHECK_THAT(bad("cases:\n  - {name: a}\nfactors: {torque: 1}\n"), Catch::Contains("torque"));
}
