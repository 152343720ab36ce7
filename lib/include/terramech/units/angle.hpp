#pragma once
/// @file angle.hpp
/// The two factors between degrees and radians. Inside terramech every angle is in radians;
/// degrees appear only where a value is read or written. (Some code still writes
/// `180.0 / std::numbers::pi` inside its expressions; the factor instead could change the last
/// bit of a result, so it is left as it is.)

#include <numbers>

namespace terramech::units {

/// One degree in radians [rad/deg]: `slope_deg * kRadiansPerDegree` is in radians.
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

/// One radian in degrees [deg/rad]: `angle_rad * kDegreesPerRadian` is in degrees.
inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

}  // namespace terramech::units
