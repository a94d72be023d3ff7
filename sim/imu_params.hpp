#pragma once

namespace talon::sim {

/// Error model of the flight controller's IMU, sampled every physics step: accelerometer
/// (specific force in B) and gyro (w_WB_B), each with white noise per sample and a bias per
/// axis that is a Gauss-Markov process (std *_bias_std, correlation bias_correlation_s: nearly
/// constant over a trial); and a compass heading with a constant bias plus white noise.
struct ImuParams {
  double accel_noise_std_m_s2 = 0.05;
  double accel_bias_std_m_s2 = 0.05;
  double gyro_noise_std_rad_s = 0.003;
  double gyro_bias_std_rad_s = 0.002;
  double bias_correlation_s = 600.0;
  double compass_bias_std_rad = 0.02;
  double compass_noise_std_rad = 0.01;
};

}  // namespace talon::sim
