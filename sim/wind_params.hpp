#pragma once

namespace talon::sim {

/// Mean wind plus gusts. Directions are where the wind blows towards, counter-clockwise from
/// world x (east), so 90 degrees is a wind blowing north.
struct WindParams {
  double mean_speed_m_s = 0.0;
  double direction_rad = 0.0;
  /// Standard deviation of each horizontal gust component (along and across the mean wind).
  double gust_std_m_s = 0.0;
  double vertical_gust_std_m_s = 0.0;
  /// Turbulence length scale; the gusts' correlation time is length / airspeed.
  double gust_length_m = 30.0;
  double air_density_kgpm3 = 1.225;
};

}  // namespace talon::sim
