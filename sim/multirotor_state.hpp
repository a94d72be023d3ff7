#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace talon::sim {

/// The true, changing state of one multirotor, read from the physics after each step.
struct MultirotorState {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  /// Angular velocity of the body, expressed in the body frame.
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();
  /// Actual rotor speeds (after motor lag), one per rotor.
  std::vector<double> rotor_speed_rad_s;
  /// Rotor speeds the autopilot asked for.
  std::vector<double> rotor_speed_command_rad_s;
  /// A crashed or failed vehicle has its motors off for good.
  bool motors_off = false;
  bool crashed = false;

  /// Heading: the angle of body x projected on the world x-y plane, from world x.
  double Yaw_rad() const;
};

}  // namespace talon::sim
