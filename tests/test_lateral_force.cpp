// The slip-angle wheel of Ishigami et al. (2007), in the form of models.md (reference) section
// 13, with its Table I parameters: at zero slip angle it is the project's Wong-Reece wheel
// (independently integrated), the lateral force is odd in the slip angle, it grows with it,
// and the vertical force carries the load.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "terramech/error.hpp"
#include "terramech/models/lateral_force.hpp"
#include "terramech/models/wong_reece.hpp"

using namespace terramech;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRadius = 0.09;  // Ishigami 2007 Table I
constexpr double kWidth = 0.11;
constexpr double kLoad = 64.68;

}  // namespace

TEST_CASE("at zero slip angle the model is the Wong-Reece wheel with the same parameters") {
  const LateralForceSoil s = ishigami_2007_soil();
  WongReeceSoil w;
  w.n0 = s.n;
  w.k_c = s.k_c;
  w.k_phi = s.k_phi;
  w.cohesion = s.cohesion;
  w.tan_phi = std::tan(s.phi);
  w.shear_modulus = s.k_x0;  // k_x at beta = 0
  w.coefficients = {s.a0, s.a1, 0.0};
  for (const double slip : {0.05, 0.2, 0.5}) {
    INFO(slip);
    const LateralForces f = lateral_forces(s, kRadius, kWidth, kLoad, slip, 0.0);
    const WongReeceResult r = evaluate_wong_reece_wheel(w, 2 * kRadius, kWidth, {}, kLoad, slip);
    REQUIRE(!f.immobilised);
    CHECK(f.vertical == Approx(kLoad).epsilon(1e-9));
    CHECK(f.entry_angle == Approx(r.angles.theta_1).epsilon(1e-7));
    CHECK(f.longitudinal == Approx(r.forces.drawbar_pull).epsilon(1e-6));
    CHECK(f.torque == Approx(r.forces.torque).epsilon(1e-6));
    CHECK(f.lateral == 0.0);
  }
}

TEST_CASE("the lateral force is odd in the slip angle and opposes the lateral velocity") {
  const LateralForceSoil s = ishigami_2007_soil();
  double previous = 0.0;
  for (const double beta_deg : {5.0, 10.0, 20.0, 30.0}) {
    INFO(beta_deg);
    const LateralForces plus = lateral_forces(s, kRadius, kWidth, kLoad, 0.2, beta_deg * kDeg);
    const LateralForces minus = lateral_forces(s, kRadius, kWidth, kLoad, 0.2, -beta_deg * kDeg);
    CHECK(plus.lateral < 0.0);
    CHECK(minus.lateral == Approx(-plus.lateral).epsilon(1e-12));
    CHECK(minus.longitudinal == Approx(plus.longitudinal).epsilon(1e-12));
    CHECK(plus.vertical == Approx(kLoad).epsilon(1e-9));
    CHECK(-plus.lateral > previous);  // grows with the slip angle
    previous = -plus.lateral;
    CHECK(plus.side_bulldozing > 0.0);
    CHECK(plus.side_bulldozing < -plus.lateral);
  }
  // The lateral force stays of the order of the load (Ishigami's measured range is below W).
  CHECK(previous < kLoad);
}

TEST_CASE("slip-angle wheel inputs are checked") {
  const LateralForceSoil s = ishigami_2007_soil();
  CHECK_THROWS_AS(lateral_forces(s, 0.0, kWidth, kLoad, 0.2, 0.1), InputError);
  CHECK_THROWS_AS(lateral_forces(s, kRadius, kWidth, -1.0, 0.2, 0.1), InputError);
  CHECK_THROWS_AS(lateral_forces(s, kRadius, kWidth, kLoad, 1.0, 0.1), InputError);
  CHECK_THROWS_AS(lateral_forces(s, kRadius, kWidth, kLoad, 0.2, 2.0), InputError);
  CHECK(lateral_forces(s, kRadius, kWidth, 1e6, 0.2, 0.1).immobilised);
}

TEST_CASE("the slip angle moves drawbar pull and sinkage only through k_x(beta)") {
  // In the model's form (models.md reference section 13) the longitudinal shear displacement
  // j_x and the normal stress do not depend on beta: with k_x constant (the traverse's soils,
  // make_lateral_force_soil) F_x, F_z and the sinkage are those at beta = 0; with Ishigami's
  // Toyoura k_x = 0.036 + 0.043 beta the drawbar pull falls as beta grows.
  LateralForceSoil constant_k = ishigami_2007_soil();
  constant_k.k_x1 = 0.0;
  constant_k.k_y1 = 0.0;
  for (const double slip : {0.1, 0.3}) {
    const LateralForces straight =
        lateral_forces(constant_k, kRadius, kWidth, kLoad, slip, 0.0, 1e-9);
    for (const double beta : {5.0, 15.0, 30.0}) {
      const LateralForces f =
          lateral_forces(constant_k, kRadius, kWidth, kLoad, slip, beta * kDeg, 1e-9);
      CHECK(f.longitudinal == Approx(straight.longitudinal).epsilon(1e-9));
      CHECK(f.sinkage == Approx(straight.sinkage).epsilon(1e-9));
      CHECK(std::abs(f.lateral) > 0.0);
    }
  }
  const LateralForceSoil toyoura = ishigami_2007_soil();
  double previous = lateral_forces(toyoura, kRadius, kWidth, kLoad, 0.3, 0.0, 1e-9).longitudinal;
  for (const double beta : {10.0, 20.0, 30.0}) {
    const double dp =
        lateral_forces(toyoura, kRadius, kWidth, kLoad, 0.3, beta * kDeg, 1e-9).longitudinal;
    CHECK(dp < previous);
    previous = dp;
  }
}
