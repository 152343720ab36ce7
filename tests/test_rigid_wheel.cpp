// The closed-form Bekker rigid wheel.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "fixtures.hpp"
#include "terramech/models/rigid_wheel.hpp"

using namespace terramech;
using test_fixtures::lunar_soil;

namespace {

const RigidWheel kLrvWheel{0.813, 0.229, {}};

}  // namespace

TEST_CASE("compaction resistance of an Apollo LRV wheel matches Akin's worked example") {
  // D. L. Akin, ENAE 788X "Terramechanics 1" (University of Maryland), LRV example: 259 N on
  // one 0.813 m x 0.229 m wheel on lunar soil gives R_c = 28.3 N per wheel, 113 N for four.
  const SoilModel soil = make_soil_model(lunar_soil(), 1.62);
  const auto r = evaluate_bekker_wheel(soil, kLrvWheel, 259.0, 0.0);
  CHECK(r.compaction_resistance == Approx(28.3).margin(0.05));
  CHECK(4 * r.compaction_resistance == Approx(113.0).margin(0.5));
  CHECK(r.valid());
}

TEST_CASE("for n = 1 the compaction resistance is the white paper's closed form") {
  // NASA LTV white paper (Li and Bingham 2022): for n = 1,
  // R_c = 0.85854 (W^4 / ((k_c + b k_phi) D^2))^(1/3) per wheel.
  const SoilModel soil = make_soil_model(lunar_soil(), 1.62);
  for (double load = 50.0; load < 2000.0; load *= 1.3) {
    const auto r = evaluate_bekker_wheel(soil, kLrvWheel, load, 0.0);
    const double k = 1400.0 + 0.229 * 820000.0;
    const double expected = 0.85854 * std::cbrt(std::pow(load, 4) / (k * 0.813 * 0.813));
    CHECK(r.compaction_resistance == Approx(expected).epsilon(1e-5));
  }
}

TEST_CASE("the evaluated wheel agrees with the separate formulas") {
  const SoilModel soil = make_soil_model(lunar_soil(), 1.62);
  const auto r = evaluate_bekker_wheel(soil, kLrvWheel, 400.0, 0.3, true, BulldozingOnset::full);
  const double z = rigid_wheel_sinkage(soil.bekker, 0.813, 0.229, 400.0);
  CHECK(r.sinkage == Approx(z).epsilon(1e-14));
  CHECK(r.compaction_resistance ==
        Approx(compaction_resistance(soil.bekker, 0.229, z)).epsilon(1e-13));
  CHECK(r.entry_angle == Approx(entry_angle(0.813, z)).epsilon(1e-14));
  CHECK(r.contact_length == Approx(contact_length(0.813, z)).epsilon(1e-14));
  CHECK(r.bulldozing_resistance ==
        Approx(bulldozing_resistance(soil.shear, soil.unit_weight, 0.229, z, r.entry_angle))
            .epsilon(1e-13));
  const double h_max = max_soil_thrust(soil.shear, 0.229 * r.contact_length, 400.0);
  CHECK(r.max_soil_thrust == Approx(h_max).epsilon(1e-14));
  CHECK(r.soil_thrust ==
        Approx(h_max * janosi_hanamoto_factor(0.3, r.contact_length, 0.0178)).epsilon(1e-14));
  CHECK(r.drawbar_pull ==
        Approx(r.soil_thrust - r.compaction_resistance - r.bulldozing_resistance).epsilon(1e-14));
  // The rut is consistent: pressing the rim to the sinkage z is the closed form's premise,
  // z = r (1 - cos theta_1).
  CHECK(0.5 * 0.813 * (1 - std::cos(r.entry_angle)) == Approx(z).epsilon(1e-12));
}

TEST_CASE("sinkage grows with load and falls with width and diameter") {
  const SoilModel soil = make_soil_model(lunar_soil(), 1.62);
  double previous = 0.0;
  for (double load = 10.0; load < 5000.0; load *= 1.2) {
    const double z = evaluate_bekker_wheel(soil, kLrvWheel, load, 0.0).sinkage;
    CHECK(z > previous);
    CHECK(evaluate_bekker_wheel(soil, {0.813, 0.3, {}}, load, 0.0).sinkage < z);
    CHECK(evaluate_bekker_wheel(soil, {1.0, 0.229, {}}, load, 0.0).sinkage < z);
    previous = z;
  }
}

TEST_CASE("thrust and drawbar pull rise with slip towards the Mohr-Coulomb limit") {
  const SoilModel soil = make_soil_model(lunar_soil(), 1.62);
  double previous = -1e300;
  for (double i = 0.0; i <= 1.0; i += 0.05) {
    const auto r = evaluate_bekker_wheel(soil, kLrvWheel, 259.0, i);
    CHECK(r.drawbar_pull > previous);
    CHECK(r.soil_thrust <= r.max_soil_thrust);
    previous = r.drawbar_pull;
  }
  const auto at_zero = evaluate_bekker_wheel(soil, kLrvWheel, 259.0, 0.0);
  CHECK(at_zero.soil_thrust == 0.0);
  CHECK(at_zero.drawbar_pull == -(at_zero.compaction_resistance + at_zero.bulldozing_resistance));
}

TEST_CASE("a wheel sinking past D/6 is flagged and one sinking to its radius is immobilised") {
  const SoilModel soil = make_soil_model(lunar_soil(), 1.62);
  const RigidWheel small{0.2, 0.05, {}};
  bool saw_large = false;
  bool saw_immobilised = false;
  for (double load = 10.0; load < 1e6; load *= 1.5) {
    const auto r = evaluate_bekker_wheel(soil, small, load, 0.5);
    const double z = r.closed_form_sinkage;
    CHECK(r.large_sinkage == (z > 0.2 / 6));
    CHECK(r.immobilised == (z >= 0.1));
    if (r.immobilised) {
      saw_immobilised = true;
      CHECK_FALSE(r.valid());
      CHECK(r.drawbar_pull == 0.0);
      CHECK(warnings(r, small).front().find("immobilised") == 0);
    } else {
      CHECK(std::isfinite(r.drawbar_pull));
      if (r.large_sinkage) saw_large = true;
    }
  }
  CHECK(saw_large);
  CHECK(saw_immobilised);
}

TEST_CASE("extreme inputs give finite numbers or an immobilised result, never NaN") {
  const SoilModel soil = make_soil_model(lunar_soil(), 1.62);
  for (const double load : {1e-300, 1e-9, 1.0, 1e9, 1e300}) {
    for (const double d : {1e-6, 0.1, 100.0}) {
      const auto r = evaluate_bekker_wheel(soil, {d, 0.1, {}}, load, 0.2);
      CHECK((r.immobilised || (std::isfinite(r.sinkage) && std::isfinite(r.drawbar_pull))));
    }
  }
}

TEST_CASE("grousers raise thrust, and sparse grousers are warned about") {
  const SoilModel soil = make_soil_model(lunar_soil(), 1.62);
  const auto smooth = evaluate_bekker_wheel(soil, kLrvWheel, 259.0, 0.2);
  const auto lugged = evaluate_bekker_wheel(soil, {0.813, 0.229, {40, 0.01}}, 259.0, 0.2);
  CHECK(lugged.soil_thrust > smooth.soil_thrust);
  CHECK(lugged.sinkage == smooth.sinkage);
  CHECK_FALSE(lugged.grouser_spacing_exceeds_contact);
  const auto sparse = evaluate_bekker_wheel(soil, {0.813, 0.229, {8, 0.01}}, 259.0, 0.2);
  CHECK(sparse.grouser_spacing_exceeds_contact);
  CHECK(warnings(sparse, {0.813, 0.229, {8, 0.01}}).size() == 1);
}
