#pragma once

#include <string>
#include <vector>

namespace talon::sim {

/// The faults a scenario injects, each at a given sim time.
struct FaultSpec {
  /// A camera delivers no frames during [start_s, start_s + duration_s).
  struct CameraDropout {
    int uav_index = 0;
    std::string camera = "forward";
    double start_s = 0.0;
    double duration_s = 0.0;
  };
  /// A UAV's motors stop at time_s; it falls.
  struct UavFailure {
    int uav_index = 0;
    double time_s = 0.0;
  };
  /// From start_s on, a UAV's GNSS errors are multiplied by noise_scale.
  struct GnssDegradation {
    int uav_index = 0;
    double start_s = 0.0;
    double noise_scale = 1.0;
  };

  /// The first `count` times a UAV's tip meets a balloon fast enough to pop it, it glances
  /// off instead (a miss), and stays blunt for blunt_s after each: the mission must see the
  /// balloon still standing when it revisits, and retry.
  struct SpikeMisses {
    int uav_index = 0;
    int count = 1;
    double blunt_s = 2.0;
  };

  std::vector<CameraDropout> camera_dropouts;
  std::vector<SpikeMisses> spike_misses;
  std::vector<UavFailure> uav_failures;
  std::vector<GnssDegradation> gnss_degradations;
};

}  // namespace talon::sim
