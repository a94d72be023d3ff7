#include "perception/tracking/box_kalman_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace talon::perception {

void BoxKalmanParams::Validate() const {
  for (double value : {centre_accel_std_px_s2, size_accel_std_px_s2, centre_measurement_std_px,
                       size_measurement_std_px, initial_rate_std_px_s}) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw std::invalid_argument("BoxKalmanParams: every noise level must be positive, got " +
                                  std::to_string(value));
    }
  }
}

BoxKalmanFilter::BoxKalmanFilter(const Eigen::Vector4d& box_cxcywh_px,
                                 const BoxKalmanParams& params) {
  params.Validate();
  for (int i = 0; i < 4; ++i) {
    const bool centre = i < 2;
    value_[i] = box_cxcywh_px[i];
    rate_[i] = 0.0;
    const double r = centre ? params.centre_measurement_std_px : params.size_measurement_std_px;
    const double a = centre ? params.centre_accel_std_px_s2 : params.size_accel_std_px_s2;
    measurement_var_[i] = r * r;
    accel_var_[i] = a * a;
    cov_[i] = {r * r, 0.0, params.initial_rate_std_px_s * params.initial_rate_std_px_s};
  }
}

void BoxKalmanFilter::Predict(double dt_s) {
  if (!(dt_s >= 0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("BoxKalmanFilter::Predict: dt_s must be finite and >= 0, got " +
                                std::to_string(dt_s));
  }
  const double dt2 = dt_s * dt_s;
  for (int i = 0; i < 4; ++i) {
    value_[i] += dt_s * rate_[i];
    Block& p = cov_[i];
    // F = [[1, dt], [0, 1]]; Q = q [[dt^4/4, dt^3/2], [dt^3/2, dt^2]].
    const double q = accel_var_[i];
    const double p_vv = p.p_vv + 2 * dt_s * p.p_vr + dt2 * p.p_rr + q * 0.25 * dt2 * dt2;
    const double p_vr = p.p_vr + dt_s * p.p_rr + q * 0.5 * dt2 * dt_s;
    const double p_rr = p.p_rr + q * dt2;
    p = {p_vv, p_vr, p_rr};
  }
}

void BoxKalmanFilter::Update(const Eigen::Vector4d& box_cxcywh_px) {
  for (int i = 0; i < 4; ++i) {
    Block& p = cov_[i];
    const double innovation = box_cxcywh_px[i] - value_[i];
    const double s = p.p_vv + measurement_var_[i];
    const double k_v = p.p_vv / s;
    const double k_r = p.p_vr / s;
    value_[i] += k_v * innovation;
    rate_[i] += k_r * innovation;
    // P <- (I - K H) P, written out for the 2x2 block.
    p = {(1 - k_v) * p.p_vv, (1 - k_v) * p.p_vr, p.p_rr - k_r * p.p_vr};
  }
}

Eigen::Vector4d BoxKalmanFilter::box_cxcywh_px() const {
  return {value_[0], value_[1], std::max(1.0, value_[2]), std::max(1.0, value_[3])};
}

BoxKalmanFilter::State BoxKalmanFilter::state() const {
  State x;
  for (int i = 0; i < 4; ++i) {
    x[i] = value_[i];
    x[i + 4] = rate_[i];
  }
  return x;
}

BoxKalmanFilter::Covariance BoxKalmanFilter::covariance() const {
  Covariance p = Covariance::Zero();
  for (int i = 0; i < 4; ++i) {
    p(i, i) = cov_[i].p_vv;
    p(i, i + 4) = p(i + 4, i) = cov_[i].p_vr;
    p(i + 4, i + 4) = cov_[i].p_rr;
  }
  return p;
}

}  // namespace talon::perception
