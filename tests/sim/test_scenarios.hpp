#pragma once

#include <Eigen/Core>

#include "sim/scenario.hpp"

namespace talon::sim::testing {

/// One M600 hovering at p_WB in still air, no balloons, no cameras: the smallest world.
inline Scenario HoveringUav(const Eigen::Vector3d& p_WB, double yaw_rad = 0.0) {
  Scenario scenario;
  scenario.name = "test";
  scenario.uavs.front().p_WB = p_WB;
  scenario.uavs.front().yaw_rad = yaw_rad;
  scenario.uavs.front().cameras.clear();
  scenario.uavs.front().depth.enabled = false;
  return scenario;
}

}  // namespace talon::sim::testing
