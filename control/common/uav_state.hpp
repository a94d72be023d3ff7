#pragma once

#include <Eigen/Core>

#include "control/frames/rotation.hpp"

namespace talon::control {

/// What guidance needs to know about its own vehicle at one instant: the estimated pose and
/// velocity of the body in world ENU, and its angular velocity (of B in W, expressed in B,
/// as the autopilot's gyros report it).
struct UavState {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
  Rotation<World, Body> R_WB;
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();
};

}  // namespace talon::control
