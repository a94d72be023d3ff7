#pragma once

#include <Eigen/Core>

#include "sim/estimator_params.hpp"
#include "sim/scenario.hpp"

namespace talon::sim::testing {

/// Navigation sensors without any error (the filter still assumes its usual noises): tests
/// of the airframe use it so that what they measure is the physics, and tests of the filter
/// switch on the errors they are about.
inline EstimatorParams PerfectNavigation() {
  EstimatorParams params;
  params.gnss.horizontal_noise_std_m = 0.0;
  params.gnss.vertical_noise_std_m = 0.0;
  params.gnss.velocity_noise_std_m_s = 0.0;
  params.gnss.bias_std_m = 0.0;
  params.gnss.bias_random_walk_m_sqrt_s = 0.0;
  params.imu.accel_noise_std_m_s2 = 0.0;
  params.imu.accel_bias_std_m_s2 = 0.0;
  params.imu.gyro_noise_std_rad_s = 0.0;
  params.imu.gyro_bias_std_rad_s = 0.0;
  params.imu.compass_bias_std_rad = 0.0;
  params.imu.compass_noise_std_rad = 0.0;
  return params;
}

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
