#pragma once

#include <string>

#include "sim/camera_frame.hpp"
#include "sim/scenario.hpp"

namespace talon::sim {

/// Which camera to look through, and when.
struct SnapshotRequest {
  int uav_index = 0;
  std::string camera = "forward";
  double time_s = 0.0;
};

/// Runs the scenario with every UAV commanded to hold still until request.time_s (physics
/// only, so it is quick) and renders the requested camera then. Throws
/// std::invalid_argument for a UAV index or camera name the scenario does not have.
CameraFrame TakeSnapshot(const Scenario& scenario, const SnapshotRequest& request);

}  // namespace talon::sim
