#pragma once

#include <Eigen/Core>
#include <random>

#include "sim/imu_params.hpp"
#include "sim/multirotor_state.hpp"

namespace talon::sim {

/// One IMU sample: the accelerometer's specific force f_B = R_BW * (a_WB - g_W), the gyro's
/// body rate and the compass heading (from world x, counter-clockwise).
struct ImuSample {
  double time_s = 0.0;
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_WB_B = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
};

/// The flight controller's IMU and compass (see ImuParams for the error model), sampled once
/// per physics step from the true motion. The acceleration is the change of the true
/// velocity over the step, so contact and thrust forces alike show in the specific force.
class Imu {
 public:
  Imu(const ImuParams& params, std::mt19937_64 noise);

  /// The sample of the vehicle in `truth` at time_s; the first one takes it as unaccelerated.
  ImuSample Measure(const MultirotorState& truth, double time_s);
  const ImuParams& params() const { return params_; }

 private:
  double Draw() { return unit_normal_(noise_); }

  ImuParams params_;
  std::mt19937_64 noise_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  bool started_ = false;
  double last_time_s_ = 0.0;
  Eigen::Vector3d last_v_WB_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_B_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_B_ = Eigen::Vector3d::Zero();
  double compass_bias_rad_ = 0.0;
};

}  // namespace talon::sim
