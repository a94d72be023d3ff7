#pragma once

#include <string>

namespace talon::sim {

/// Immutable description of a UAV's depth sensor: range to the balloons visible in one of
/// its cameras, at its own rate, with noise std = noise_std_m + noise_per_m2 * range^2
/// (stereo-like: the error grows with the square of the range).
struct DepthSensorSpec {
  bool enabled = true;
  /// The camera whose view decides which balloons are visible.
  std::string camera = "forward";
  double rate_hz = 15.0;
  double min_range_m = 0.2;
  double max_range_m = 12.0;
  double noise_std_m = 0.02;
  double noise_per_m2 = 0.002;
};

}  // namespace talon::sim
