#include "sim/gnss_receiver.hpp"

#include <cmath>

#include "sim/check.hpp"

namespace talon::sim {

GnssReceiver::GnssReceiver(const GnssParams& params, std::mt19937_64 noise)
    : params_(params), noise_(std::move(noise)) {
  TALON_SIM_CHECK(params.rate_hz > 0.0 && params.bias_random_walk_m_sqrt_s >= 0.0);
}

GnssFix GnssReceiver::Measure(const MultirotorState& truth, double time_s) {
  if (!started_) {
    for (int axis = 0; axis < 3; ++axis)
      bias_W_(axis) = params_.bias_std_m * unit_normal_(noise_);
    started_ = true;
  } else {
    const double dt_s = time_s - last_fix_s_;
    TALON_SIM_CHECK(dt_s >= 0.0);
    // A random walk's increment over dt has variance q * dt, whatever the fix rate.
    const double step_std_m = params_.bias_random_walk_m_sqrt_s * std::sqrt(dt_s);
    for (int axis = 0; axis < 3; ++axis)
      bias_W_(axis) += step_std_m * unit_normal_(noise_);
  }
  last_fix_s_ = time_s;
  const Eigen::Vector3d noise_std_m(params_.horizontal_noise_std_m, params_.horizontal_noise_std_m,
                                    params_.vertical_noise_std_m);
  GnssFix fix;
  fix.time_s = time_s;
  for (int axis = 0; axis < 3; ++axis) {
    const double noise_m = noise_std_m(axis) * unit_normal_(noise_);
    const double velocity_noise_m_s = params_.velocity_noise_std_m_s * unit_normal_(noise_);
    fix.p_WB(axis) = truth.p_WB(axis) + scale_ * (bias_W_(axis) + noise_m);
    fix.v_WB(axis) = truth.v_WB(axis) + scale_ * velocity_noise_m_s;
  }
  return fix;
}

}  // namespace talon::sim
