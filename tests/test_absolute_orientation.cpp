// Horn's (1987) closed-form absolute orientation (RPAT eq. 4): known rigid motions are
// recovered exactly, noise is averaged in the least-squares sense, and bad sets are refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "terramech/error.hpp"
#include "terramech/numerics/random.hpp"
#include "terramech/traverse/absolute_orientation.hpp"

using namespace terramech;

namespace {

// Rotation about the unit axis (ax, ay, az) by `angle` (Rodrigues' formula), then translation.
RigidTransform motion(Vector3 axis, double angle, Vector3 t) {
  const double c = std::cos(angle), s = std::sin(angle), v = 1 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  RigidTransform m;
  m.rotation = {{{c + x * x * v, x * y * v - z * s, x * z * v + y * s},
                 {y * x * v + z * s, c + y * y * v, y * z * v - x * s},
                 {z * x * v - y * s, z * y * v + x * s, c + z * z * v}}};
  m.translation = t;
  return m;
}

// Six wheel contact points of a rover 2.8 m long and 2.6 m wide.
const std::vector<Vector3> kWheels{{1.4, 1.3, 0.0},  {0.0, 1.3, 0.05},   {-1.4, 1.3, 0.0},
                                   {1.4, -1.3, 0.0}, {0.0, -1.3, -0.02}, {-1.4, -1.3, 0.1}};

}  // namespace

TEST_CASE("a known rigid motion is recovered to rounding") {
  const double n = 1.0 / std::sqrt(3.0);
  for (const auto& [axis, angle] :
       {std::pair<Vector3, double>{{0, 0, 1}, 0.3}, {{n, n, n}, 2.0}, {{1, 0, 0}, -0.7}}) {
    const RigidTransform truth = motion(axis, angle, {0.5, -2.0, 0.1});
    std::vector<Vector3> moved;
    for (const auto& p : kWheels)
      moved.push_back(truth.apply(p));
    const RigidTransform found = absolute_orientation(kWheels, moved);
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(found.translation[i] == Approx(truth.translation[i]).margin(1e-12));
      for (std::size_t j = 0; j < 3; ++j) {
        CHECK(found.rotation[i][j] == Approx(truth.rotation[i][j]).margin(1e-12));
      }
    }
    // Unit quaternion (w, x, y, z) = (cos(a/2), sin(a/2) axis), w >= 0.
    const double sign = std::cos(angle / 2) < 0 ? -1.0 : 1.0;
    CHECK(found.quaternion[0] == Approx(sign * std::cos(angle / 2)).margin(1e-12));
    CHECK(found.quaternion[1] == Approx(sign * std::sin(angle / 2) * axis[0]).margin(1e-12));
  }
  // A pure yaw of 0.3 rad is read back as the yaw change.
  const RigidTransform yaw = motion({0, 0, 1}, 0.3, {0.05, 0.01, 0});
  std::vector<Vector3> moved;
  for (const auto& p : kWheels)
    moved.push_back(yaw.apply(p));
  CHECK(absolute_orientation(kWheels, moved).yaw() == Approx(0.3).margin(1e-12));
}

TEST_CASE("the identity for unmoved points, the translation alone for a shift") {
  const RigidTransform same = absolute_orientation(kWheels, kWheels);
  CHECK(same.quaternion[0] == Approx(1.0).margin(1e-15));
  CHECK(same.translation[0] == Approx(0.0).margin(1e-15));
  std::vector<Vector3> shifted;
  for (const auto& p : kWheels)
    shifted.push_back({p[0] + 0.05, p[1], p[2]});
  const RigidTransform t = absolute_orientation(kWheels, shifted);
  CHECK(t.translation[0] == Approx(0.05).margin(1e-14));
  CHECK(t.yaw() == Approx(0.0).margin(1e-14));
}

TEST_CASE("with noise the residual is no larger than with the true motion") {
  const RigidTransform truth = motion({0, 0, 1}, 0.1, {0.2, 0.1, 0.0});
  TerrainRandom random(5, TerrainStream::fbm);
  std::vector<Vector3> noisy;
  for (const auto& p : kWheels) {
    Vector3 q = truth.apply(p);
    for (double& c : q)
      c += 0.01 * random.normal();
    noisy.push_back(q);
  }
  const auto residual = [&](const RigidTransform& t) {
    double sum = 0;
    for (std::size_t i = 0; i < kWheels.size(); ++i) {
      const Vector3 q = t.apply(kWheels[i]);
      for (std::size_t k = 0; k < 3; ++k)
        sum += (q[k] - noisy[i][k]) * (q[k] - noisy[i][k]);
    }
    return sum;
  };
  const RigidTransform found = absolute_orientation(kWheels, noisy);
  CHECK(residual(found) <= residual(truth));
  // Small perturbations of the optimum do not lower the residual (it is a minimum).
  for (const double d : {-1e-4, 1e-4}) {
    RigidTransform nudged = found;
    nudged.translation[1] += d;
    CHECK(residual(nudged) >= residual(found));
    const RigidTransform turn = motion({0, 0, 1}, d, {0, 0, 0});
    RigidTransform turned = found;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) {
        double s = 0;
        for (std::size_t k = 0; k < 3; ++k)
          s += turn.rotation[i][k] * found.rotation[k][j];
        turned.rotation[i][j] = s;
      }
    CHECK(residual(turned) >= residual(found) - 1e-15);
  }
}

TEST_CASE("weights: a zero-weight point is ignored") {
  const RigidTransform truth = motion({0, 0, 1}, 0.2, {1, 0, 0});
  std::vector<Vector3> moved;
  for (const auto& p : kWheels)
    moved.push_back(truth.apply(p));
  moved[0] = {100, 100, 100};  // an outlier with no weight
  const RigidTransform found = absolute_orientation(kWheels, moved, {0, 1, 1, 1, 1, 1});
  CHECK(found.yaw() == Approx(0.2).margin(1e-12));
  CHECK_THROWS_AS(absolute_orientation(kWheels, moved, {0, 0, 0, 0, 0, 0}), InputError);
  CHECK_THROWS_AS(absolute_orientation(kWheels, moved, {-1, 1, 1, 1, 1, 1}), InputError);
  CHECK_THROWS_AS(absolute_orientation(kWheels, {}), InputError);
}
