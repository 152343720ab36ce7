#pragma once
/// @file motor.hpp
/// A drive motor's torque-speed envelope at the wheel (docs/models.md, "Motor limits").

#include <optional>

namespace terramech {

/// What a drive motor can give at its wheel, after its gearing: the stall torque, and at
/// speed either the straight torque-speed line of a DC motor at its supply voltage (to the
/// no-load speed) or a power limit, or both (the smaller torque holds).
struct MotorEnvelope {
  double stall_torque = 0.0;            ///< at zero speed [N m], > 0
  std::optional<double> max_power;      ///< mechanical, at the wheel [W], > 0
  std::optional<double> no_load_speed;  ///< wheel speed where the torque falls to 0 [rad/s]
};

/// The largest driving torque [N m] the motor gives its wheel at `angular_speed` [rad/s]
/// (the magnitude is used): `T_s (1 - |w| / w_0)` with a no-load speed w_0 (a DC motor at
/// constant supply voltage: its torque-speed characteristic is a straight line from the stall
/// torque to the no-load speed; Citizen Micro, "Basic Characteristics of DC Motors"), capped at
/// `P_max / |w|` with a power limit, and never below 0 or above the stall torque T_s.
[[nodiscard]] double motor_torque_limit(const MotorEnvelope& motor, double angular_speed);

}  // namespace terramech
