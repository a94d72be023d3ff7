#pragma once

#include <Eigen/Core>
#include <random>

#include "sim/wind_params.hpp"

namespace talon::sim {

/// The wind over the arena: the mean wind plus Dryden-style gusts, uniform in space.
/// Each gust component is the first-order (exponentially correlated) Dryden form, a
/// Gauss-Markov process with correlation time T = gust_length_m / V, V the mean wind speed
/// (at least 1 m/s so calm air still decorrelates). It is discretised exactly,
///   g[k+1] = a * g[k] + sigma * sqrt(1 - a^2) * n[k],  a = exp(-dt / T),  n ~ N(0, 1),
/// so its stationary standard deviation is sigma for any dt, with no dt scaling to get
/// wrong (the classic bug scales white noise by dt and makes gusts tens of times too weak).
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
  WindParams params_;
  std::mt19937_64 noise_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  Eigen::Vector3d mean_W_ = Eigen::Vector3d::Zero();
  /// Gust components along the mean wind, across it, and vertical.
  Eigen::Vector3d gust_local_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gust_W_ = Eigen::Vector3d::Zero();
};

}  // namespace talon::sim
