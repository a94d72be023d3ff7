#pragma once

#include "sim/gnss_params.hpp"
#include "sim/imu_params.hpp"
#include "sim/navigation_filter_params.hpp"

namespace talon::sim {

/// The vehicle's navigation: its sensors, the filter that fuses them (which the autopilot
/// flies on) and how its estimate reaches the mission: published at rate_hz, each estimate
/// arriving latency_s after the instant it describes, as DJI's OSDK delivers it.
struct EstimatorParams {
  double rate_hz = 50.0;
  double latency_s = 0.03;
  GnssParams gnss;
  ImuParams imu;
  NavigationFilterParams filter;
  /// Multiplies every GNSS error (a degraded-GNSS fault).
  double gnss_noise_scale = 1.0;
};

}  // namespace talon::sim
