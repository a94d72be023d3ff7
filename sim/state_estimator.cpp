#include "sim/state_estimator.hpp"

#include <cmath>

#include "sim/check.hpp"

namespace talon::sim {

double EstimatedState::Yaw_rad() const {
  const Eigen::Vector3d x_B_W = q_WB * Eigen::Vector3d::UnitX();
  return std::atan2(x_B_W.y(), x_B_W.x());
}

StateEstimator::StateEstimator(const EstimatorParams& params, std::mt19937_64 gnss_noise,
                               std::mt19937_64 imu_noise)
    : params_(params),
      gnss_noise_(std::move(gnss_noise)),
      imu_noise_(std::move(imu_noise)),
      gnss_scale_(params.gnss_noise_scale) {
  TALON_SIM_CHECK(params.rate_hz > 0.0);
}

double StateEstimator::Markov(double value, double sigma, double correlation_s, double dt_s,
                              double unit_draw) {
  const double a = std::exp(-dt_s / correlation_s);
  return a * value + sigma * std::sqrt(1.0 - a * a) * unit_draw;
}

void StateEstimator::Update(const MultirotorState& truth, double time_s) {
  const double period_s = 1.0 / params_.rate_hz;
  if (initialised_ && time_s - last_update_s_ < period_s - 1e-9) return;
  const Eigen::Vector3d gnss_std(params_.gnss_horizontal_noise_std_m,
                                 params_.gnss_horizontal_noise_std_m,
                                 params_.gnss_vertical_noise_std_m);
  if (!initialised_) {
    // Start every error from its stationary distribution.
    for (int axis = 0; axis < 3; ++axis) {
      position_noise_(axis) = gnss_std(axis) * Draw(gnss_noise_);
      position_bias_(axis) = params_.gnss_bias_std_m * Draw(gnss_noise_);
      velocity_noise_(axis) = params_.velocity_noise_std_mps * Draw(imu_noise_);
      gyro_bias_(axis) = params_.gyro_bias_std_radps * Draw(imu_noise_);
    }
    attitude_bias_ = Eigen::Vector3d(params_.tilt_bias_std_rad * Draw(imu_noise_),
                                     params_.tilt_bias_std_rad * Draw(imu_noise_),
                                     params_.yaw_bias_std_rad * Draw(imu_noise_));
    initialised_ = true;
  } else {
    const double dt_s = time_s - last_update_s_;
    for (int axis = 0; axis < 3; ++axis) {
      position_noise_(axis) = Markov(position_noise_(axis), gnss_std(axis),
                                     params_.gnss_noise_correlation_s, dt_s, Draw(gnss_noise_));
      position_bias_(axis) = Markov(position_bias_(axis), params_.gnss_bias_std_m,
                                    params_.gnss_bias_correlation_s, dt_s, Draw(gnss_noise_));
      velocity_noise_(axis) = Markov(velocity_noise_(axis), params_.velocity_noise_std_mps,
                                     params_.velocity_noise_correlation_s, dt_s, Draw(imu_noise_));
    }
  }
  last_update_s_ = time_s;

  const Eigen::Vector3d attitude_error(
      attitude_bias_.x() + params_.attitude_noise_std_rad * Draw(imu_noise_),
      attitude_bias_.y() + params_.attitude_noise_std_rad * Draw(imu_noise_),
      attitude_bias_.z() + params_.attitude_noise_std_rad * Draw(imu_noise_));
  Eigen::Vector3d gyro_noise;
  for (int axis = 0; axis < 3; ++axis) {
    gyro_noise(axis) = params_.gyro_noise_std_radps * Draw(imu_noise_);
  }
  estimate_.time_s = time_s;
  estimate_.p_WB = truth.p_WB + gnss_scale_ * (position_noise_ + position_bias_);
  estimate_.v_WB = truth.v_WB + gnss_scale_ * velocity_noise_;
  // A small error rotation in world axes, applied on the left: R_WB_est = R_err * R_WB.
  const double angle_rad = attitude_error.norm();
  const Eigen::Quaterniond q_error =
      angle_rad > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, attitude_error / angle_rad))
                      : Eigen::Quaterniond::Identity();
  estimate_.q_WB = (q_error * truth.q_WB).normalized();
  estimate_.w_WB_B = truth.w_WB_B + gyro_bias_ + gyro_noise;
}

}  // namespace talon::sim
