// The track model under uniform pressure.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "fixtures.hpp"
#include "quadrature.hpp"
#include "terramech/models/track.hpp"

using namespace terramech;
using test_fixtures::dry_sand;

TEST_CASE("track sinkage inverts the pressure-sinkage relation") {
  const SoilModel soil = make_soil_model(dry_sand(), gravity::earth);
  const Track track{2.67, 0.38, {}};
  const auto r = evaluate_track(soil, track, 50e3, 0.1);
  CHECK(r.ground_pressure == Approx(50e3 / (2.67 * 0.38)).epsilon(1e-15));
  CHECK(bekker_pressure(soil.bekker, 0.38, r.sinkage) == Approx(r.ground_pressure).epsilon(1e-13));
}

TEST_CASE("track compaction resistance is the work of pressing the rut, b * integral of p dz") {
  const SoilModel soil = make_soil_model(dry_sand(), gravity::earth);
  const Track track{2.67, 0.38, {}};
  const auto r = evaluate_track(soil, track, 50e3, 0.0);
  const double work = test_support::simpson(
      [&](double z) { return 0.38 * bekker_pressure(soil.bekker, 0.38, z); }, 0.0, r.sinkage);
  CHECK(r.compaction_resistance == Approx(work).epsilon(1e-8));
}

TEST_CASE("track thrust tends to the Mohr-Coulomb limit over a long track at full slip") {
  const SoilModel soil = make_soil_model(dry_sand(), gravity::earth);
  const auto r = evaluate_track(soil, {100.0, 0.5, {}}, 50e3, 1.0);
  // i l / K = 10^4, so the factor is 1 - 10^-4.
  CHECK(r.soil_thrust == Approx(r.max_soil_thrust * (1.0 - 1e-4)).epsilon(1e-12));
  CHECK(r.max_soil_thrust ==
        Approx(50.0 * 1040.0 + 50e3 * std::tan(28.0 * std::numbers::pi / 180)));
}

TEST_CASE("track sinkage grows with load and falls with width, drawbar pull rises with slip") {
  const SoilModel soil = make_soil_model(dry_sand(), gravity::earth);
  double previous = 0.0;
  for (double load = 1e3; load < 2e5; load *= 1.5) {
    const double z = evaluate_track(soil, {2.67, 0.38, {}}, load, 0.0).sinkage;
    CHECK(z > previous);
    CHECK(evaluate_track(soil, {2.67, 0.5, {}}, load, 0.0).sinkage < z);
    previous = z;
  }
  double dp = -1e300;
  for (double i = 0.0; i <= 1.0; i += 0.1) {
    const auto r = evaluate_track(soil, {2.67, 0.38, {}}, 50e3, i);
    CHECK(r.drawbar_pull > dp);
    dp = r.drawbar_pull;
  }
}

TEST_CASE("a track wider than long uses its length as the plate size") {
  const SoilModel soil = make_soil_model(dry_sand(), gravity::earth);
  const auto wide = evaluate_track(soil, {0.3, 0.6, {}}, 5e3, 0.0);
  CHECK(wide.width_exceeds_length);
  CHECK(bekker_pressure(soil.bekker, 0.3, wide.sinkage) == Approx(wide.ground_pressure));
}
