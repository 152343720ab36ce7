#include "terramech/performance/maneuverability.hpp"

#include "terramech/error.hpp"

namespace terramech {

SkidLayout skid_layout(const Vehicle& v) {
  if (v.tracks) return {v.tracks->contact_length, 0};
  if (v.legs) {
    throw InputError("vehicle \"" + v.id + "\": skid steering is modelled for wheels and tracks");
  }
  if (!v.geometry.wheelbase) {
    throw InputError("vehicle \"" + v.id + "\": skid steering needs geometry.wheelbase");
  }
  return {*v.geometry.wheelbase, v.wheels->per_rut};
}

SkidSteering skid_steering(const Vehicle& v, const VehiclePerformance& level) {
  if (!v.steering || v.steering->kind != SteeringKind::skid) {
    throw InputError("vehicle \"" + v.id + "\": skid steering needs steering.type skid");
  }
  if (!v.geometry.track_width) {
    throw InputError("vehicle \"" + v.id + "\": skid steering needs geometry.track_width");
  }
  const SkidLayout layout = skid_layout(v);
  const double mu = *v.steering->lateral_resistance_coefficient;
  const double tread = *v.geometry.track_width;
  SkidSteering s;
  for (const auto& e : level.elements)
    s.max_thrust += e.max_soil_thrust;
  s.resistance = level.totals.compaction_resistance + level.totals.bulldozing_resistance;
  s.moment = turning_resistance_moment(mu, level.weight, layout);
  s.margin = skid_steering_margin(s.max_thrust, s.resistance, level.weight, s.moment, tread);
  s.turning_radius =
      skid_turning_radius(s.max_thrust, s.resistance, level.weight, mu, tread, layout);
  return s;
}

double steered_turning_radius(const Vehicle& v) {
  if (!v.steering || v.steering->kind == SteeringKind::skid) {
    throw InputError("vehicle \"" + v.id +
                     "\": a steered-wheel turning radius needs steering.type ackermann or "
                     "four-wheel");
  }
  if (!v.geometry.wheelbase || !v.geometry.track_width) {
    throw InputError("vehicle \"" + v.id +
                     "\": the turning radius needs geometry.wheelbase and geometry.track_width");
  }
  return steered_turning_radius(*v.geometry.wheelbase, *v.geometry.track_width,
                                *v.steering->max_steer_angle,
                                v.steering->kind == SteeringKind::four_wheel);
}

}  // namespace terramech
