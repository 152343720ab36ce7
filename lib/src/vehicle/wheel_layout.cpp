#include "vehicle/wheel_layout.hpp"

#include <algorithm>
#include <cstddef>

namespace terramech::detail {

RockerSide rocker_side(const Chassis& c, double front, double middle, double rear) {
  RockerSide s{front, middle, rear, 0.0, 0.0};
  s.bogie = c.bogie_pivot ? *c.bogie_pivot : 0.5 * (middle + rear);
  s.rocker = c.rocker_pivot ? *c.rocker_pivot : s.bogie + (front - s.bogie) / 3.0;
  return s;
}

std::optional<RockerSide> rocker_bogie_side(const Vehicle& v) {
  if (!v.chassis || v.chassis->suspension != Chassis::Suspension::rocker_bogie || !v.wheels ||
      v.wheels->per_rut != 3) {
    return std::nullopt;
  }
  const auto& p = v.chassis->wheel_positions;
  if (p.size() >= 3) return rocker_side(*v.chassis, p[0][0], p[1][0], p[2][0]);
  if (!v.geometry.wheelbase) return std::nullopt;
  const double l = *v.geometry.wheelbase;
  return rocker_side(*v.chassis, 0.5 * l, 0.0, -0.5 * l);
}

std::array<double, 3> rocker_bogie_loads(const RockerSide& side, double normal, double tan_theta,
                                         double radius, std::optional<double> cg_height,
                                         bool& lifts) {
  const double r = cg_height ? radius : 0.0;
  const double above_pivots = cg_height ? *cg_height - radius : 0.0;
  const double l_f = side.front - side.rocker, l_b = side.rocker - side.bogie;
  const double l_m = side.middle - side.bogie, l_r = side.bogie - side.rear;
  double front = normal * (l_b - above_pivots * tan_theta) / (l_f + l_b + r * tan_theta);
  lifts = !(front >= 0.0 && front <= normal);
  front = std::clamp(front, 0.0, normal);
  const double bogie = normal - front;
  double middle = bogie * (l_r - r * tan_theta) / (l_m + l_r);
  lifts = lifts || !(middle >= 0.0 && middle <= bogie);
  middle = std::clamp(middle, 0.0, bogie);
  return {front, middle, bogie - middle};
}

namespace {

// Normal loads per axle [N]: equal, or (with wheelbase and CG height) the linear distribution
// of an equal-stiffness suspension with the CG midway along the wheelbase. Axles that the
// linear distribution would load below zero lift off, front first, and the distribution is
// solved again over the axles still on the ground, so the loads always sum to `normal_total`
// and balance the moment of `along_slope` about the CG. For two axles this is the exact moment
// balance N_f = W cos(theta)/2 - W sin(theta) h / L. The vehicle tips over when the rear axle
// alone is left and the moment still lifts it: tan(theta) > (L/2)/h.
void axle_loads(const Vehicle& v, int axles, double normal_total, double along_slope,
                bool& transferred, bool& tipped, std::vector<double>& loads) {
  loads.assign(static_cast<std::size_t>(axles), normal_total / axles);
  transferred = false;
  tipped = false;
  if (const std::optional<RockerSide> side = rocker_bogie_side(v)) {
    // The rocker-bogie's own statics, per side alike: with a CG height the moment balances
    // on the slope, without one the lever-arm shares of its pivots.
    transferred = v.geometry.cg_height.has_value();
    const double tan_theta = normal_total > 0.0 ? along_slope / normal_total : 0.0;
    const auto n = rocker_bogie_loads(*side, normal_total, tan_theta, 0.5 * v.wheels->diameter,
                                      v.geometry.cg_height, tipped);
    loads.assign(n.begin(), n.end());
    return;
  }
  if (axles < 2 || !v.geometry.wheelbase || !v.geometry.cg_height) return;
  transferred = true;
  const double l = *v.geometry.wheelbase;
  const double moment = -along_slope * *v.geometry.cg_height;  // sum N_k x_k must equal this
  // Axle positions x_k = L/2 - L k/(n - 1), forward (uphill) positive.
  auto x = [&](int k) { return 0.5 * l - l * k / (axles - 1); };
  if (moment < normal_total * x(axles - 1)) {
    tipped = true;  // even the rear axle alone cannot carry the moment
    loads.assign(static_cast<std::size_t>(axles), 0.0);
    loads.back() = normal_total;
    return;
  }
  // Axles [first, axles) on the ground; the front ones lift off one by one.
  for (int first = 0; first < axles; ++first) {
    const int on = axles - first;
    loads.assign(static_cast<std::size_t>(axles), 0.0);
    if (on == 1) {
      loads.back() = normal_total;
      return;
    }
    double mean_x = 0.0;
    for (int k = first; k < axles; ++k)
      mean_x += x(k);
    mean_x /= on;
    double spread = 0.0;
    for (int k = first; k < axles; ++k)
      spread += (x(k) - mean_x) * (x(k) - mean_x);
    const double slope = (moment - normal_total * mean_x) / spread;
    for (int k = first; k < axles; ++k) {
      loads[static_cast<std::size_t>(k)] = normal_total / on + slope * (x(k) - mean_x);
    }
    if (loads[static_cast<std::size_t>(first)] >= 0.0) return;
  }
}

}  // namespace

std::vector<WheelSlot> wheel_layout(const Vehicle& v, double normal_total, double along_slope,
                                    bool& transferred, bool& tipped) {
  std::vector<WheelSlot> slots;
  wheel_layout(v, normal_total, along_slope, transferred, tipped, slots);
  return slots;
}

void wheel_layout(const Vehicle& v, double normal_total, double along_slope, bool& transferred,
                  bool& tipped, std::vector<WheelSlot>& slots) {
  const WheelSet& w = *v.wheels;
  const int axles = w.per_rut;
  const int ruts = w.count / w.per_rut;
  thread_local std::vector<double> per_axle;
  axle_loads(v, axles, normal_total, along_slope, transferred, tipped, per_axle);
  slots.clear();
  slots.reserve(static_cast<std::size_t>(w.count));
  for (int rut = 0; rut < ruts; ++rut) {
    bool ahead_on_ground = false;
    for (int axle = 0; axle < axles; ++axle) {
      WheelSlot s;
      s.axle = axle;
      s.rut = rut;
      // Driven wheels are counted from the rear axle forward.
      s.driven = (axles - 1 - axle) * ruts + rut < w.driven;
      s.normal_load = per_axle[static_cast<std::size_t>(axle)] / ruts;
      if (!(s.normal_load > 0.0)) s.normal_load = 0.0;
      s.on_ground = s.normal_load > 0.0;
      // The first wheel of its rut on the ground meets virgin soil and bulldozes.
      s.leading = s.on_ground && !ahead_on_ground;
      ahead_on_ground = ahead_on_ground || s.on_ground;
      slots.push_back(s);
    }
  }
}

}  // namespace terramech::detail
