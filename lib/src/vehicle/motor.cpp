#include "terramech/vehicle/motor.hpp"

#include <algorithm>
#include <cmath>

namespace terramech {

double motor_torque_limit(const MotorEnvelope& motor, double angular_speed) {
  const double w = std::abs(angular_speed);
  double torque = motor.stall_torque;
  if (motor.no_load_speed) torque *= std::max(0.0, 1.0 - w / *motor.no_load_speed);
  if (motor.max_power && w > 0.0) torque = std::min(torque, *motor.max_power / w);
  return std::max(0.0, torque);
}

}  // namespace terramech
