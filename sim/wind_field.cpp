#include "sim/wind_field.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "sim/check.hpp"

namespace talon::sim {
namespace {

// Second-order Dryden filter in state space, with a = 1 / T and unit white-noise input:
//   z1' = a (w - z1),  z2' = a (z1 - z2),  y = sqrt(3) z1 + (1 - sqrt(3)) z2,
// which is y = (1 + sqrt(3) T s) / (1 + T s)^2 w. Its stationary covariance solves
// A P + P A^T + a^2 e1 e1^T = 0: P = a [[1/2, 1/4], [1/4, 1/4]], and then var(y) = a, so the
// unit-variance process uses P0 = P / a.
const Eigen::Matrix2d kP0 = (Eigen::Matrix2d() << 0.5, 0.25, 0.25, 0.25).finished();
const Eigen::Vector2d kOutput(std::sqrt(3.0), 1.0 - std::sqrt(3.0));

}  // namespace

WindField::WindField(const WindParams& params, std::mt19937_64 noise)
    : params_(params), noise_(std::move(noise)) {
  TALON_SIM_CHECK(params.gust_std_m_s >= 0.0 && params.vertical_gust_std_m_s >= 0.0);
  TALON_SIM_CHECK(params.gust_length_m > 0.0);
  mean_W_ = params.mean_speed_m_s *
            Eigen::Vector3d(std::cos(params.direction_rad), std::sin(params.direction_rad), 0);
  // Start every filter in its stationary distribution: no warm-up transient.
  const Eigen::Matrix2d stationary_factor = kP0.llt().matrixL();
  along_ = unit_normal_(noise_);
  across_ = stationary_factor * Draw2();
  vertical_ = stationary_factor * Draw2();
  Step(0.0);
}

double WindField::CorrelationTime_s() const {
  return params_.gust_length_m / std::max(1.0, params_.mean_speed_m_s);
}

Eigen::Vector2d WindField::Draw2() {
  const double first = unit_normal_(noise_);
  return Eigen::Vector2d(first, unit_normal_(noise_));
}

void WindField::Discretise(double dt_s) {
  const double T = CorrelationTime_s();
  const double decay = std::exp(-dt_s / T);
  along_decay_ = decay;
  along_innovation_ = std::sqrt(1.0 - decay * decay);
  // Phi = exp(A dt) for A = a [[-1, 0], [1, -1]]: a repeated pole.
  phi_ << decay, 0.0, decay * dt_s / T, decay;
  const Eigen::Matrix2d q = kP0 - phi_ * kP0 * phi_.transpose();
  // Cholesky by hand: for dt << T, q is nearly singular (noise reaches z2 only through z1)
  // and rounding could make its determinant slightly negative; clamp instead of NaN.
  const double l11 = std::sqrt(std::max(0.0, q(0, 0)));
  const double l21 = l11 > 0.0 ? q(1, 0) / l11 : 0.0;
  noise_factor_ << l11, 0.0, l21, std::sqrt(std::max(0.0, q(1, 1) - l21 * l21));
  cached_dt_s_ = dt_s;
}

void WindField::Step(double dt_s) {
  TALON_SIM_CHECK(dt_s >= 0.0);
  if (dt_s > 0.0) {
    if (dt_s != cached_dt_s_) Discretise(dt_s);
    along_ = along_decay_ * along_ + along_innovation_ * unit_normal_(noise_);
    across_ = phi_ * across_ + noise_factor_ * Draw2();
    vertical_ = phi_ * vertical_ + noise_factor_ * Draw2();
  }
  const Eigen::Vector3d gust_local(params_.gust_std_m_s * along_,
                                   params_.gust_std_m_s * kOutput.dot(across_),
                                   params_.vertical_gust_std_m_s * kOutput.dot(vertical_));
  const double c = std::cos(params_.direction_rad);
  const double s = std::sin(params_.direction_rad);
  gust_W_ = Eigen::Vector3d(c * gust_local.x() - s * gust_local.y(),
                            s * gust_local.x() + c * gust_local.y(), gust_local.z());
}

}  // namespace talon::sim
