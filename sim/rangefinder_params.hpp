#pragma once

namespace talon::sim {

/// A downward laser rangefinder, as competition multirotors carry for their height (a Garmin
/// LIDAR-Lite v3: up to 40 m, +-2.5 cm). It reads the distance along the body's -z axis to the
/// arena's floor (z = 0) plus white noise of noise_std_m, at rate_hz; a reading outside
/// [min_range_m, max_range_m] is no reading. The navigation filter takes range x cos(tilt),
/// its own estimated tilt, as a height measurement, and ignores readings taken tilted past
/// max_tilt_deg. Only the floor is modelled: a balloon or pole under the beam is not seen.
struct RangefinderParams {
  bool enabled = true;
  double rate_hz = 50.0;
  double noise_std_m = 0.02;
  double min_range_m = 0.05;
  double max_range_m = 40.0;
  double max_tilt_deg = 30.0;
};

}  // namespace talon::sim
