#include "wheel_layout.hpp"

#include <cstddef>

namespace terramech::detail {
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
