#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace talon::sim {

/// The pose and velocity the mission believes, with the time they were estimated at.
struct EstimatedState {
  double time_s = 0.0;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  /// Angular velocity of the body, expressed in the body frame (from the gyro).
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();

  /// Heading of the estimated attitude, from world x, counter-clockwise.
  double Yaw_rad() const;
};

}  // namespace talon::sim
