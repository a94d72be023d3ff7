#pragma once

#include <Eigen/Core>

namespace talon::control {

/// What the mission sends the autopilot each tick, as the reference design does to a DJI
/// flight controller: a world-frame velocity and a yaw rate about world z (counter-clockwise
/// positive, seen from above).
struct VelocityCommand {
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
  double yaw_rate_rad_s = 0.0;
};

}  // namespace talon::control
