#pragma once

#include <numbers>

namespace talon::control {

/// Degrees to radians, for the edges (CLI, XML ports) where the user types degrees.
constexpr double DegToRad(double angle_deg) {
  return angle_deg * std::numbers::pi / 180.0;
}

/// Radians to degrees, for reports.
constexpr double RadToDeg(double angle_rad) {
  return angle_rad * 180.0 / std::numbers::pi;
}

/// The same angle in [-pi, pi), so that a yaw error takes the short way round.
double WrapAngle(double angle_rad);

}  // namespace talon::control
