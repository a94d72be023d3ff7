#pragma once

namespace talon::sim {

/// Error model of the pose estimate the mission sees (GNSS fused with an IMU). Each error is
/// a Gauss-Markov process: fast noise (a fused estimate wanders, it does not jump) plus a
/// slow bias, so position is off by about a metre for minutes, as a non-RTK GNSS is.
struct EstimatorParams {
  double rate_hz = 50.0;
  double gnss_horizontal_noise_std_m = 0.3;
  double gnss_vertical_noise_std_m = 0.5;
  double gnss_noise_correlation_s = 1.0;
  double gnss_bias_std_m = 0.7;
  double gnss_bias_correlation_s = 300.0;
  double velocity_noise_std_mps = 0.05;
  double velocity_noise_correlation_s = 0.3;
  /// Roll and pitch error: a constant bias per run (IMU mounting and accelerometer bias)
  /// plus noise; yaw (from the compass) has a larger bias.
  double tilt_bias_std_rad = 0.005;
  double yaw_bias_std_rad = 0.02;
  double attitude_noise_std_rad = 0.002;
  double gyro_bias_std_radps = 0.002;
  double gyro_noise_std_radps = 0.01;
  /// Multiplies every GNSS error (a degraded-GNSS fault).
  double gnss_noise_scale = 1.0;
};

}  // namespace talon::sim
