#pragma once

#include <Eigen/Core>
#include <random>

#include "sim/wind_params.hpp"

namespace talon::sim {

/// The wind over the arena: the mean wind plus Dryden gusts, uniform in space, with the
/// correlation time T = gust_length_m / V, V the mean wind speed (at least 1 m/s so calm air
/// still decorrelates). Along the mean wind the gust is Dryden's first-order form,
///   H_u(s) ~ 1 / (1 + T s);
/// across it and vertically, Dryden's second-order form,
///   H_v(s) = H_w(s) ~ (1 + sqrt(3) T s) / (1 + T s)^2.
/// Each filter is sampled exactly: with state x, x[k+1] = Phi x[k] + n[k], Phi = exp(A dt)
/// and cov(n) = P - Phi P Phi^T, P the filter's stationary covariance, so the gust's
/// standard deviation is the configured one for any dt. There is no dt scaling of white noise
/// to get wrong (the classic bug that makes gusts tens of times too weak).
class WindField {
 public:
  /// Starts the gusts from their stationary distribution, so there is no warm-up.
  WindField(const WindParams& params, std::mt19937_64 noise);

  /// Stage "wind": advances the gusts by dt_s.
  void Step(double dt_s);
  /// The air's velocity now.
  Eigen::Vector3d v_W() const { return mean_W_ + gust_W_; }
  /// The gust part only (v_W() minus the mean wind).
  const Eigen::Vector3d& gust_W() const { return gust_W_; }
  const WindParams& params() const { return params_; }
  /// The gusts' correlation time.
  double CorrelationTime_s() const;

 private:
  void Discretise(double dt_s);
  Eigen::Vector2d Draw2();

  WindParams params_;
  std::mt19937_64 noise_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  Eigen::Vector3d mean_W_ = Eigen::Vector3d::Zero();
  /// Along-wind filter state (unit variance).
  double along_ = 0.0;
  /// Cross-wind and vertical filter states (two per axis; output variance 1).
  Eigen::Vector2d across_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d vertical_ = Eigen::Vector2d::Zero();
  /// Discretisation for the last dt: along-wind decay, second-order Phi and noise factor.
  double cached_dt_s_ = -1.0;
  double along_decay_ = 0.0;
  double along_innovation_ = 0.0;
  Eigen::Matrix2d phi_ = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d noise_factor_ = Eigen::Matrix2d::Zero();
  Eigen::Vector3d gust_W_ = Eigen::Vector3d::Zero();
};

}  // namespace talon::sim
