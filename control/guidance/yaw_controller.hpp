#pragma once

namespace talon::control {

/// Proportional yaw alignment, saturated: yaw_rate = clamp(gain * wrap(yaw_desired - yaw),
/// +-yaw_rate_max). Every law in this library that turns the vehicle uses this one.
struct YawController {
  double gain_1_s = 1.5;
  double yaw_rate_max_rad_s = 1.0;

  /// Throws std::invalid_argument on a non-positive or non-finite gain or limit.
  void Validate() const;

  /// Yaw rate about world z that turns the body from yaw_WB_rad toward yaw_WB_desired_rad
  /// the short way round.
  double Command(double yaw_WB_rad, double yaw_WB_desired_rad) const;
};

}  // namespace talon::control
