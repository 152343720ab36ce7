#include "traverse/side_slip.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "terramech/models/slope.hpp"
#include "terramech/units/angle.hpp"

namespace terramech::detail {
namespace {

constexpr double kZeroPlus = 1e-9;  // [rad]: the lateral shear there is 1e-9 of its size at 1 rad

// The cell [k, k + 1] of `nodes` holding x, and the fraction of the way across it (clamped).
std::pair<std::size_t, double> locate(const std::vector<double>& nodes, double x) {
  if (x <= nodes.front()) return {0, 0.0};
  if (x >= nodes.back()) return {nodes.size() - 2, 1.0};
  const auto it = std::upper_bound(nodes.begin(), nodes.end(), x);
  const auto k = static_cast<std::size_t>(it - nodes.begin()) - 1;
  return {k, (x - nodes[k]) / (nodes[k + 1] - nodes[k])};
}

}  // namespace

const std::vector<double>& SideSlip::angles() {
  static const std::vector<double> a = [] {
    std::vector<double> out;
    for (const double d :
         {0.0, 0.25, 0.5, 1.0, 2.0, 3.0, 5.0, 7.0, 10.0, 14.0, 18.0, 23.0, 30.0, 40.0})
      out.push_back(d * units::kRadiansPerDegree);
    return out;
  }();
  return a;
}

const std::vector<double>& SideSlip::slips() {
  static const std::vector<double> s{0.0, 0.05, 0.1, 0.2, 0.35, 0.5, 0.7, 0.9};
  return s;
}

SideSlip::SideSlip(const Vehicle& v, const std::vector<Soil>& soils) : v_(v) {
  for (const Soil& s : soils) {
    soils_.push_back(make_lateral_force_soil(s, v.gravity));
    ids_.push_back(s.id);
    assumed_.push_back(!s.lateral);
  }
  tables_.resize(soils.size());
}

std::vector<std::string> SideSlip::assumed_lateral_modulus() const {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < tables_.size(); ++k)
    if (!tables_[k].empty() && assumed_[k]) out.push_back(ids_[k]);
  return out;
}

double SideSlip::coefficient(int soil, double slip, double beta) {
  auto& t = tables_[static_cast<std::size_t>(soil)];
  const auto& a = angles();
  const auto& s = slips();
  if (t.empty()) {
    const WheelSet& w = *v_.wheels;
    const double load = weight(v_) / w.count;
    const LateralForceSoil& ls = soils_[static_cast<std::size_t>(soil)];
    constexpr double kTolerance = 1e-4;  // the table's interpolation error is far larger
    for (const double i : s) {
      // With k_x independent of the slip angle the vertical force is too (j_x and tau_x do not
      // depend on it): the entry angle is solved once per slip.
      const LateralForces level =
          lateral_forces(ls, 0.5 * w.diameter, w.width, load, i, 0.0, kTolerance);
      for (const double b : a) {
        if (level.immobilised) {
          t.push_back(0.0);
          continue;
        }
        // The side bulldozing acts with the sign of the slip angle: at 0 the force jumps from 0
        // to the bulldozing term, so the first node holds the limit from above (0+), and the
        // interpolation never runs across the jump.
        const double angle = b > 0.0 ? b : kZeroPlus;
        const LateralForces f = lateral_forces_at(ls, 0.5 * w.diameter, w.width, i, angle,
                                                  level.entry_angle, kTolerance);
        t.push_back(std::max(0.0, -f.lateral) / load);
      }
    }
  }
  const auto [si, sf] = locate(s, std::clamp(slip, 0.0, s.back()));
  const auto [ai, af] = locate(a, std::abs(beta));
  const auto at = [&](std::size_t i, std::size_t j) { return t[i * a.size() + j]; };
  const double low = at(si, ai) + af * (at(si, ai + 1) - at(si, ai));
  const double high = at(si + 1, ai) + af * (at(si + 1, ai + 1) - at(si + 1, ai));
  return low + sf * (high - low);
}

Drift SideSlip::drift(const std::vector<SideWheel>& wheels, double lateral) {
  Drift d;
  const double need = std::abs(lateral);
  const auto capacity = [&](double beta) {
    double c = 0.0;
    for (const SideWheel& w : wheels)
      c += coefficient(w.soil, w.slip, beta) * w.load;
    return c - need;
  };
  const auto& a = angles();
  double prev = capacity(a.front());
  if (prev >= 0.0) return d;
  for (std::size_t k = 1; k < a.size(); ++k) {
    const double now = capacity(a[k]);
    if (now >= 0.0) {
      // The capacity is linear between the tabulated angles: the crossing is exact.
      d.angle = a[k - 1] + (a[k] - a[k - 1]) * (-prev) / (now - prev);
      return d;
    }
    prev = now;
  }
  d.holds = false;
  d.angle = a.back();
  d.shortfall = -prev;
  return d;
}

}  // namespace terramech::detail
