// Bulldozing at shallow sinkage (docs/models.md section 3): the onset factor and the wheel.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "terramech/models/rigid_wheel.hpp"
#include "terramech/soil/soil_file.hpp"

using namespace terramech;

TEST_CASE("the onset ramp is 0 below 0.04 D, 1 above 0.08 D, monotone and C1") {
  CHECK(bulldozing_onset_factor(BulldozingOnset::onset, 0.0) == 0.0);
  CHECK(bulldozing_onset_factor(BulldozingOnset::onset, 0.04) == 0.0);
  CHECK(bulldozing_onset_factor(BulldozingOnset::onset, 0.06) == Approx(0.5).epsilon(1e-12));
  CHECK(bulldozing_onset_factor(BulldozingOnset::onset, 0.08) == 1.0);
  CHECK(bulldozing_onset_factor(BulldozingOnset::onset, 0.3) == 1.0);
  double last = 0.0;
  for (double u = 0.0; u <= 0.1; u += 1e-4) {
    const double f = bulldozing_onset_factor(BulldozingOnset::onset, u);
    CHECK(f >= last);
    // No step anywhere: the largest change over 1e-4 of z/D is below the ramp's slope bound
    // 1.5/0.04 = 37.5 per unit z/D.
    CHECK(f - last <= 37.5 * 1e-4 + 1e-12);
    last = f;
  }
  // Zero slope at both ends of the ramp (the derivative of 3t^2 - 2t^3 vanishes at 0 and 1).
  const double h = 1e-7;
  CHECK(bulldozing_onset_factor(BulldozingOnset::onset, 0.04 + h) / h < 1e-3);
  CHECK((1.0 - bulldozing_onset_factor(BulldozingOnset::onset, 0.08 - h)) / h < 1e-3);
  // RMPET's threshold as written, 0.06 D; none; full.
  CHECK(bulldozing_onset_factor(BulldozingOnset::threshold, 0.0599) == 0.0);
  CHECK(bulldozing_onset_factor(BulldozingOnset::threshold, 0.0601) == 1.0);
  CHECK(bulldozing_onset_factor(BulldozingOnset::none, 0.5) == 0.0);
  CHECK(bulldozing_onset_factor(BulldozingOnset::full, 0.001) == 1.0);
}

TEST_CASE("a wheel's bulldozing is Bekker's times the onset, and warns above the load") {
  const Soil s =
      load_soil_file(std::filesystem::path(TERRAMECH_SOURCE_DIR) / "soils" / "lunar-regolith.yaml");
  const SoilModel model = make_soil_model(s, 1.62);
  // Rashid-like: 0.2 m x 0.08 m wheel, 4 N; z/D about 0.017, where Bekker's shape factor is
  // large: the classical term exceeds the load, the onset gives none (issue 11).
  const RigidWheel small{0.2, 0.08, {}};
  const auto full = evaluate_bekker_wheel(model, small, 4.05, 0.2, true, BulldozingOnset::full);
  const auto onset = evaluate_bekker_wheel(model, small, 4.05, 0.2, true, BulldozingOnset::onset);
  REQUIRE(full.sinkage / 0.2 < 0.04);
  CHECK(full.bulldozing_resistance > full.load);
  CHECK(onset.bulldozing_resistance == 0.0);
  CHECK(onset.drawbar_pull == Approx(full.drawbar_pull + full.bulldozing_resistance));
  const auto w = warnings(full, small);
  CHECK(std::any_of(w.begin(), w.end(), [](const std::string& m) {
    return m.find("exceeds the wheel's load") != std::string::npos;
  }));
  // Deep enough, the onset is Bekker's term itself.
  for (double load = 50.0; load < 5000.0; load *= 1.5) {
    const RigidWheel wheel{0.5, 0.1, {}};
    const auto f = evaluate_bekker_wheel(model, wheel, load, 0.2, true, BulldozingOnset::full);
    const auto o = evaluate_bekker_wheel(model, wheel, load, 0.2, true, BulldozingOnset::onset);
    if (f.immobilised) break;
    const double factor = bulldozing_onset_factor(BulldozingOnset::onset, f.sinkage / 0.5);
    CHECK(o.bulldozing_resistance == Approx(factor * f.bulldozing_resistance).epsilon(1e-14));
    CHECK(o.bulldozing_resistance <= f.bulldozing_resistance);
  }
}
