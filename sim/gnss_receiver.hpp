#pragma once

#include <Eigen/Core>
#include <random>

#include "sim/gnss_params.hpp"
#include "sim/multirotor_state.hpp"

namespace talon::sim {

/// One GNSS fix: position and velocity of the antenna (taken at the body origin).
struct GnssFix {
  double time_s = 0.0;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
};

/// A GNSS receiver (see GnssParams for its error model). The caller decides when a fix is
/// due; the bias walks over the time between fixes.
class GnssReceiver {
 public:
  GnssReceiver(const GnssParams& params, std::mt19937_64 noise);

  /// The fix of the vehicle in `truth` at time_s (no earlier than the previous fix).
  GnssFix Measure(const MultirotorState& truth, double time_s);
  /// A fault: multiplies every error (bias and noise) from now on.
  void SetNoiseScale(double scale) { scale_ = scale; }
  const GnssParams& params() const { return params_; }

 private:
  GnssParams params_;
  std::mt19937_64 noise_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  double scale_ = 1.0;
  double last_fix_s_ = 0.0;
  bool started_ = false;
  Eigen::Vector3d bias_W_ = Eigen::Vector3d::Zero();
};

}  // namespace talon::sim
