#include "sim/imu.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "sim/check.hpp"

namespace talon::sim {
namespace {

constexpr double kGravity_m_s2 = 9.81;

}  // namespace

Imu::Imu(const ImuParams& params, std::mt19937_64 noise)
    : params_(params), noise_(std::move(noise)) {
  TALON_SIM_CHECK(params.bias_correlation_s > 0.0);
}

ImuSample Imu::Measure(const MultirotorState& truth, double time_s) {
  Eigen::Vector3d a_WB = Eigen::Vector3d::Zero();
  if (!started_) {
    // Start each bias from its stationary distribution.
    for (int axis = 0; axis < 3; ++axis) {
      accel_bias_B_(axis) = params_.accel_bias_std_m_s2 * Draw();
      gyro_bias_B_(axis) = params_.gyro_bias_std_rad_s * Draw();
    }
    compass_bias_rad_ = params_.compass_bias_std_rad * Draw();
    started_ = true;
  } else {
    const double dt_s = time_s - last_time_s_;
    TALON_SIM_CHECK(dt_s > 0.0);
    a_WB = (truth.v_WB - last_v_WB_) / dt_s;
    // The exact Gauss-Markov step over dt: b' = a b + sigma sqrt(1 - a^2) n.
    const double a = std::exp(-dt_s / params_.bias_correlation_s);
    const double spread = std::sqrt(1.0 - a * a);
    for (int axis = 0; axis < 3; ++axis) {
      accel_bias_B_(axis) = a * accel_bias_B_(axis) + params_.accel_bias_std_m_s2 * spread * Draw();
      gyro_bias_B_(axis) = a * gyro_bias_B_(axis) + params_.gyro_bias_std_rad_s * spread * Draw();
    }
  }
  last_time_s_ = time_s;
  last_v_WB_ = truth.v_WB;

  ImuSample sample;
  sample.time_s = time_s;
  const Eigen::Vector3d f_true_B =
      truth.q_WB.conjugate() * (a_WB + Eigen::Vector3d(0.0, 0.0, kGravity_m_s2));
  for (int axis = 0; axis < 3; ++axis) {
    sample.f_B(axis) = f_true_B(axis) + accel_bias_B_(axis) + params_.accel_noise_std_m_s2 * Draw();
    sample.w_WB_B(axis) =
        truth.w_WB_B(axis) + gyro_bias_B_(axis) + params_.gyro_noise_std_rad_s * Draw();
  }
  sample.yaw_rad =
      std::remainder(truth.Yaw_rad() + compass_bias_rad_ + params_.compass_noise_std_rad * Draw(),
                     2.0 * std::numbers::pi);
  return sample;
}

}  // namespace talon::sim
