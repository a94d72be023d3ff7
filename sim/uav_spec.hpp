#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/autopilot_params.hpp"
#include "sim/camera_spec.hpp"
#include "sim/depth_camera_spec.hpp"
#include "sim/estimator_params.hpp"
#include "sim/multirotor_params.hpp"

namespace talon::sim {

/// Immutable description of one UAV: where it starts, its airframe, autopilot, estimator and
/// sensors. A start above the ground (more than 5 cm of clearance) starts hovering.
struct UavSpec {
  std::string name = "uav1";
  Eigen::Vector3d p_WB = Eigen::Vector3d(7.0, 20.0, 0.3);
  double yaw_rad = 0.0;
  MultirotorParams multirotor;
  AutopilotParams autopilot;
  EstimatorParams estimator;
  std::vector<CameraSpec> cameras = {CameraSpec::Forward(), CameraSpec::Manipulator()};
  DepthCameraSpec depth;
};

}  // namespace talon::sim
