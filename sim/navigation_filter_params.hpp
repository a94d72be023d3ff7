#pragma once

namespace talon::sim {

/// Tuning of NavigationFilter. The attitude is a complementary filter: gyro integration
/// pulled toward the accelerometer's gravity at tilt_gain_per_s and toward the compass at
/// yaw_gain_per_s, and an integral of the same errors learns the gyro bias. The accelerometer is
/// compared with gravity plus the acceleration the GNSS velocity shows, both low-passed with
/// accel_reference_time_constant_s, so a sustained acceleration is not taken for a tilt.
/// Position and velocity: a Kalman filter per axis on [p, v], predicting with the
/// accelerometer and assuming accel_noise_std_m_s2 of white noise per IMU sample (more than
/// the accelerometer's own: horizontally the attitude error adds g * tilt error).
struct NavigationFilterParams {
  double tilt_gain_per_s = 0.5;
  double yaw_gain_per_s = 0.2;
  double accel_reference_time_constant_s = 0.3;
  double accel_noise_std_m_s2 = 0.2;
};

}  // namespace talon::sim
