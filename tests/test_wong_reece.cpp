// The Wong-Reece rigid wheel: the fast quadrature against a tight adaptive reference, the
// braked branch, continuity at zero slip, and the closed-form limit.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>

#include "fixtures.hpp"
#include "terramech/models/rigid_wheel.hpp"
#include "terramech/models/wong_reece.hpp"

using namespace terramech;
using test_fixtures::dry_sand;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kPsi = 6894.757293168361;
constexpr double kLbfPerIn3 = 4.4482216152605 / (0.0254 * 0.0254 * 0.0254);

Soil compact_sand() {
  // Wong and Reece (1967) compact sand: c = 0.1 psi, phi = 33.3 deg, k1 = 20 psi,
  // k2 = 2.5 lbf/in^3, n = 0.47, K = 1.5 in, c1 = 0.43, c2 = 0.32.
  Soil s;
  s.density = 1700;
  s.bekker = {0.47, 1.0, 1.0, {}};
  s.shear = {0.1 * kPsi, 33.3 * kDeg, 1.5 * 0.0254};
  ReeceModuli r;
  r.n = 0.47;
  r.k_1 = 20 * kPsi;
  r.k_2 = 2.5 * kLbfPerIn3;
  s.reece = r;
  s.wong_reece = WongReeceCoefficients{0.43, 0.32, 0.0};
  return s;
}

Soil loose_sand() {
  Soil s = compact_sand();
  s.shear = {0.12 * kPsi, 31.1 * kDeg, 1.5 * 0.0254};
  s.reece->n = 1.15;
  s.reece->k_1 = 0.0;
  s.reece->k_2 = 2.0 * kLbfPerIn3;
  s.wong_reece = WongReeceCoefficients{0.18, 0.32, 0.0};
  return s;
}

Soil clay() {
  // Wong Table 2.3, heavy clay (WES, 40 %): n = 0.11, small exponent.
  Soil s;
  s.density = 1700;
  s.bekker = {0.11, 1840.0, 103270.0, {}};
  s.shear = {20690.0, 6 * kDeg, 0.025};
  s.wong_reece = WongReeceCoefficients{0.4, 0.15, 0.1};
  return s;
}

}  // namespace

TEST_CASE("the fast quadrature agrees with the adaptive reference to 1e-6") {
  // Wong-Reece test wheel: r = 24.7 in, b = 6 in; and a rover wheel on sand and clay.
  struct Case {
    Soil soil;
    double diameter, width;
    std::vector<double> loads;
  };
  const std::vector<Case> cases = {
      {compact_sand(), 2 * 24.7 * 0.0254, 6 * 0.0254, {4448.0, 8896.0}},
      {loose_sand(), 2 * 24.7 * 0.0254, 6 * 0.0254, {4448.0, 8896.0}},
      {dry_sand(), 0.5, 0.2, {300.0, 1500.0}},
      {clay(), 0.5, 0.2, {300.0, 1500.0}}};
  double worst = 0.0;
  for (const auto& c : cases) {
    const auto soil = make_wong_reece_soil(c.soil, gravity::earth);
    for (const double load : c.loads) {
      for (const double slip : {-0.6, -0.2, 0.0, 0.05, 0.2, 0.5, 0.9}) {
        INFO("n " << soil.n0 << " load " << load << " slip " << slip);
        const auto fast = evaluate_wong_reece_wheel(soil, c.diameter, c.width, {}, load, slip);
        const auto ref = evaluate_wong_reece_wheel(soil, c.diameter, c.width, {}, load, slip, true);
        REQUIRE_FALSE(fast.immobilised);
        REQUIRE(fast.converged);
        CHECK(fast.vertical_force_residual < 1e-9);
        CHECK(ref.vertical_force_residual < 1e-9);
        // Relative to the natural scales: forces to the load, torque to load x radius.
        const double r = 0.5 * c.diameter;
        const double e_dp = std::abs(fast.forces.drawbar_pull - ref.forces.drawbar_pull) / load;
        const double e_t = std::abs(fast.forces.torque - ref.forces.torque) / (load * r);
        const double e_z = std::abs(fast.sinkage - ref.sinkage) / ref.sinkage;
        CHECK(e_dp < 1e-6);
        CHECK(e_t < 1e-6);
        CHECK(e_z < 1e-6);
        worst = std::max({worst, e_dp, e_t, e_z});
      }
    }
  }
  WARN("largest relative difference from the reference: " << worst);
}

TEST_CASE("a braked wheel has negative torque and drawbar pull, the model is continuous at 0") {
  const auto soil = make_wong_reece_soil(compact_sand(), gravity::earth);
  const double d = 2 * 24.7 * 0.0254;
  const double b = 6 * 0.0254;
  // At zero slip the rim still shears the soil forwards (j = r (theta - sin theta terms) > 0),
  // so the torque changes sign only at some skid; drawbar pull is negative throughout.
  double previous_torque = 1e300;
  for (const double skid : {-0.05, -0.1, -0.3, -0.5, -0.7, -1.0}) {
    const auto r = evaluate_wong_reece_wheel(soil, d, b, {}, 8896.0, skid);
    INFO("skid " << skid);
    CHECK(r.forces.drawbar_pull < 0.0);
    CHECK(r.forces.torque < previous_torque);
    CHECK_FALSE(r.tractive_efficiency.has_value());
    previous_torque = r.forces.torque;
  }
  CHECK(previous_torque < 0.0);
  // A locked wheel mobilises the full shear strength against the motion everywhere.
  const auto locked = evaluate_wong_reece_wheel(soil, d, b, {}, 8896.0, -1.0);
  const auto nearly = evaluate_wong_reece_wheel(soil, d, b, {}, 8896.0, -0.999);
  CHECK(locked.forces.torque == Approx(nearly.forces.torque).epsilon(0.01));
  const auto minus = evaluate_wong_reece_wheel(soil, d, b, {}, 8896.0, -1e-9);
  const auto plus = evaluate_wong_reece_wheel(soil, d, b, {}, 8896.0, 1e-9);
  CHECK(minus.forces.drawbar_pull == Approx(plus.forces.drawbar_pull).margin(1e-5 * 8896.0));
  CHECK(minus.forces.torque == Approx(plus.forces.torque).margin(1e-5 * 8896.0 * d));
  CHECK(minus.sinkage == Approx(plus.sinkage).epsilon(1e-6));
  // Driven: drawbar pull rises with slip up to its peak, and torque rises throughout.
  double dp = -1e300;
  double torque = -1e300;
  for (double i = 0.0; i <= 1.0; i += 0.1) {
    const auto r = evaluate_wong_reece_wheel(soil, d, b, {}, 8896.0, i);
    if (i <= 0.5) CHECK(r.forces.drawbar_pull > dp);
    CHECK(r.forces.torque > torque);
    dp = r.forces.drawbar_pull;
    torque = r.forces.torque;
  }
}

TEST_CASE("without shear and with theta_m = 0 the model tends to the closed form") {
  // With tau = 0 (c = phi = 0) and theta_m = theta_2 = 0 the vertical integral is Bekker's
  // W = b Int p dx exactly and the resistance his compaction work b Int p dz, which is
  // b k z^(n+1)/(n+1) for any sinkage. As z/D -> 0 the rut becomes the parabola of Bekker's
  // closed form, W = b k sqrt(D) z^(n+1/2) I(n) with I(n) = Int_0^1 (1 - u^2)^n du
  // = (sqrt(pi)/2) Gamma(n+1)/Gamma(n+3/2), which Bekker approximates by (3 - n)/3; so the
  // sinkages converge to the closed form times ((3 - n)/(3 I(n)))^(1/(n+1/2)).
  Soil s = dry_sand();
  s.shear = {0.0, 0.0, 0.01};
  s.wong_reece = WongReeceCoefficients{0.0, 0.0, 0.0};
  const auto wr = make_wong_reece_soil(s, gravity::earth);
  const auto cf = make_soil_model(s, gravity::earth);
  const double n = s.bekker.n;
  const double exact_integral =
      0.5 * std::sqrt(std::numbers::pi) * std::tgamma(n + 1) / std::tgamma(n + 1.5);
  const double factor = std::pow((3 - n) / (3 * exact_integral), 1 / (n + 0.5));
  double previous = 1.0;
  for (const double load : {2000.0, 500.0, 100.0, 20.0, 2.0}) {
    const auto r = evaluate_wong_reece_wheel(wr, 0.8, 0.2, {}, load, 0.0);
    const auto c = evaluate_bekker_wheel(cf, {0.8, 0.2, {}}, load, 0.0);
    const double dz = std::abs(r.sinkage / (c.sinkage * factor) - 1.0);
    INFO("load " << load << " z/D " << c.sinkage / 0.8 << " dz " << dz);
    CHECK(dz < previous);
    CHECK(r.forces.resistance ==
          Approx(compaction_resistance(s.bekker, 0.2, r.sinkage)).epsilon(1e-9));
    CHECK(r.forces.drawbar_pull == Approx(-r.forces.resistance).margin(1e-12 * load));
    previous = dz;
  }
  CHECK(previous < 1e-3);
}

TEST_CASE("a wheel the soil cannot carry is immobilised") {
  const auto soil = make_wong_reece_soil(dry_sand(), gravity::earth);
  const auto r = evaluate_wong_reece_wheel(soil, 0.1, 0.02, {}, 5000.0, 0.2);
  CHECK(r.immobilised);
}

TEST_CASE("the stresses around the rim are the integrands of the forces") {
  // Trapezoidal sums of the drawn stresses (4001 angles a side) give back the load, drawbar
  // pull and torque of evaluate_wong_reece_wheel: the page draws what the model integrates.
  // The sums' error is the trapezoidal rule's at the (cos t - cos theta_1)^n end, about
  // h^(1+n) with h = theta_1/4000: at most 5e-5 of the load here (the clay, n = 0.11).
  struct Case {
    Soil soil;
    double diameter, width, load;
    Grousers grousers;
  };
  const std::vector<Case> cases = {{compact_sand(), 2 * 24.7 * 0.0254, 6 * 0.0254, 4448.0, {}},
                                   {loose_sand(), 2 * 24.7 * 0.0254, 6 * 0.0254, 4448.0, {}},
                                   {clay(), 0.5, 0.2, 1500.0, {}},
                                   {dry_sand(), 0.5, 0.2, 300.0, {20, 0.01}}};
  for (const auto& c : cases) {
    const auto soil = make_wong_reece_soil(c.soil, gravity::earth);
    for (const double slip : {-0.3, 0.0, 0.2, 0.6}) {
      INFO("n " << soil.n0 << " slip " << slip << " grousers " << c.grousers.count);
      const auto r = evaluate_wong_reece_wheel(soil, c.diameter, c.width, c.grousers, c.load, slip);
      REQUIRE(r.converged);
      const int per_side = 4001;
      const auto s = wong_reece_rim_stresses(soil, c.diameter, c.width, c.grousers, slip,
                                             r.angles.theta_1, per_side);
      REQUIRE(s.size() == static_cast<std::size_t>(2 * per_side - 1));
      CHECK(s.front().angle == r.angles.theta_2);
      CHECK(s.back().angle == r.angles.theta_1);
      CHECK(s[per_side - 1].angle == Approx(r.angles.theta_m).epsilon(1e-14));
      // Zero at both ends, largest at theta_m.
      CHECK(s.front().normal == 0.0);
      CHECK(s.back().normal == 0.0);
      double largest = 0.0;
      for (std::size_t k = 1; k < s.size(); ++k) {
        REQUIRE(s[k].angle > s[k - 1].angle);
        largest = std::max(largest, s[k].normal);
      }
      CHECK(s[per_side - 1].normal == largest);
      double w = 0.0, dp = 0.0, t = 0.0;
      for (std::size_t k = 1; k < s.size(); ++k) {
        const double h = 0.5 * (s[k].angle - s[k - 1].angle);
        const auto f = [&](const RimStress& p) {
          return std::array<double, 3>{p.normal * std::cos(p.angle) + p.shear * std::sin(p.angle),
                                       p.shear * std::cos(p.angle) - p.normal * std::sin(p.angle),
                                       p.shear};
        };
        const auto a = f(s[k - 1]), b = f(s[k]);
        w += h * (a[0] + b[0]);
        dp += h * (a[1] + b[1]);
        t += h * (a[2] + b[2]);
      }
      const double radius = effective_radius(c.diameter, c.grousers.height);
      const double rb = radius * c.width;
      CHECK(std::abs(rb * w - c.load) < 5e-5 * c.load);
      CHECK(std::abs(rb * dp - r.forces.drawbar_pull) < 5e-5 * c.load);
      CHECK(std::abs(radius * rb * t - r.forces.torque) < 5e-5 * c.load * radius);
    }
  }
}
