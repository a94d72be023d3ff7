#pragma once

namespace talon::sim {

/// Tuning of NavigationFilter. The attitude is a complementary filter: gyro integration
/// pulled toward the accelerometer's gravity at tilt_gain_per_s and toward the compass at
/// yaw_gain_per_s, and an integral of the same errors learns the gyro bias. The accelerometer is
/// compared with gravity plus the acceleration the GNSS velocity shows, both low-passed with
/// accel_reference_time_constant_s, so a sustained acceleration is not taken for a tilt.
/// Position and velocity: a Kalman filter per axis on [p, v], predicting with the
/// accelerometer and assuming accel_noise_std_m_s2 of white noise per IMU sample (more than
/// the accelerometer's own: horizontally the attitude error adds g * tilt error). Vertically
/// the state also holds the accelerometer's bias, as PX4's and ArduPilot's filters do: the
/// height and its rate, both measured, make it observable, and unlearnt it would leave the
/// velocity estimate off by a steady part of it, so that a vehicle told to hold still climbs
/// or sinks. Its prior std is vertical_accel_bias_std_m_s2 (the IMU datasheet's); it walks by
/// vertical_accel_bias_walk_m_s2_sqrt_s (the IMU's Gauss-Markov bias, 0.05 m/s^2 over 600 s,
/// moves about 0.05 * sqrt(2 / 600) = 0.003 m/s^2 per sqrt(s)).
struct NavigationFilterParams {
  double tilt_gain_per_s = 0.5;
  double yaw_gain_per_s = 0.2;
  double accel_reference_time_constant_s = 0.3;
  double accel_noise_std_m_s2 = 0.2;
  double vertical_accel_bias_std_m_s2 = 0.05;
  double vertical_accel_bias_walk_m_s2_sqrt_s = 0.003;
};

}  // namespace talon::sim
