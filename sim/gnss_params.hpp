#pragma once

namespace talon::sim {

/// Error model of a non-RTK GNSS receiver. Each position axis reads truth + bias + white
/// noise; the bias starts from N(0, bias_std_m^2) and walks: over t seconds its variance grows
/// by bias_random_walk_m_sqrt_s^2 * t (0.03 m/sqrt(s): about 0.9 m over a 15-minute trial).
/// Height is the fix's vertical axis (no barometer is modelled); its white noise is its own.
/// Velocity (from Doppler) has white noise only.
struct GnssParams {
  double rate_hz = 10.0;
  double horizontal_noise_std_m = 0.3;
  double vertical_noise_std_m = 0.5;
  double bias_std_m = 0.7;
  double bias_random_walk_m_sqrt_s = 0.03;
  double velocity_noise_std_m_s = 0.05;
};

}  // namespace talon::sim
