#pragma once

#include <Eigen/Core>
#include <random>

#include "sim/estimated_state.hpp"
#include "sim/estimator_params.hpp"
#include "sim/multirotor_state.hpp"

namespace talon::sim {

/// Produces the pose estimate the mission sees: the truth plus the errors EstimatorParams
/// describes, updated at params.rate_hz. GNSS and IMU errors draw from separate generators.
class StateEstimator {
 public:
  StateEstimator(const EstimatorParams& params, std::mt19937_64 gnss_noise,
                 std::mt19937_64 imu_noise);

  /// Stage "estimate": call every physics step; publishes a new estimate when one is due.
  void Update(const MultirotorState& truth, double time_s);
  const EstimatedState& estimate() const { return estimate_; }
  /// A GNSS fault: multiplies every GNSS error from now on.
  void SetGnssNoiseScale(double scale) { gnss_scale_ = scale; }
  const EstimatorParams& params() const { return params_; }

 private:
  double Draw(std::mt19937_64& noise) { return unit_normal_(noise); }
  /// One exact Gauss-Markov step over dt_s of a process with stationary std sigma.
  static double Markov(double value, double sigma, double correlation_s, double dt_s,
                       double unit_draw);

  EstimatorParams params_;
  std::mt19937_64 gnss_noise_;
  std::mt19937_64 imu_noise_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  double gnss_scale_ = 1.0;
  double last_update_s_ = -1.0;
  bool initialised_ = false;
  Eigen::Vector3d position_noise_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_noise_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  EstimatedState estimate_;
};

}  // namespace talon::sim
