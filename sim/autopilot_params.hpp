#pragma once

namespace talon::sim {

/// Limits and gains of the cascaded autopilot (velocity -> attitude -> body rate).
/// Gains are bandwidths in 1/s: each loop is about three times slower than the one inside
/// it, and the rate loop is slow enough for the motors' lag (see Autopilot).
struct AutopilotParams {
  double max_tilt_rad = 0.4363323129985824;  // 25 deg
  double max_horizontal_speed_m_s = 10.0;
  double max_vertical_speed_m_s = 3.0;
  double max_horizontal_accel_m_s2 = 3.0;
  double max_vertical_accel_m_s2 = 2.0;
  double max_yaw_rate_rad_s = 1.5;
  double max_tilt_rate_rad_s = 2.0;
  double velocity_gain_per_s = 2.0;
  double velocity_integral_gain_per_s2 = 0.5;
  double attitude_gain_per_s = 6.0;
  double yaw_gain_per_s = 2.0;
  double rate_gain_per_s = 14.0;
};

}  // namespace talon::sim
