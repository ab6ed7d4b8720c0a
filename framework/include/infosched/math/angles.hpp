#pragma once
// Angles are wrapped in one place: here.

#include <numbers>

namespace infosched {

inline constexpr double kPi = std::numbers::pi;

// Wraps an angle in radians to (-pi, pi].
double wrap_angle(double radians);

inline constexpr double deg_to_rad(double degrees) { return degrees * kPi / 180.0; }
inline constexpr double rad_to_deg(double radians) { return radians * 180.0 / kPi; }

}  // namespace infosched
