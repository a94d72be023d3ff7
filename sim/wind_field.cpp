#include "sim/wind_field.hpp"

#include <algorithm>
#include <cmath>

#include "sim/check.hpp"

namespace talon::sim {

WindField::WindField(const WindParams& params, std::mt19937_64 noise)
    : params_(params), noise_(std::move(noise)) {
  TALON_SIM_CHECK(params.gust_std_mps >= 0.0 && params.vertical_gust_std_mps >= 0.0);
  TALON_SIM_CHECK(params.gust_length_m > 0.0);
  mean_W_ = params.mean_speed_mps *
            Eigen::Vector3d(std::cos(params.direction_rad), std::sin(params.direction_rad), 0);
  const Eigen::Vector3d sigma(params.gust_std_mps, params.gust_std_mps,
                              params.vertical_gust_std_mps);
  for (int axis = 0; axis < 3; ++axis)
    gust_local_(axis) = sigma(axis) * unit_normal_(noise_);
  Step(0.0);
}

double WindField::CorrelationTime_s() const {
  return params_.gust_length_m / std::max(1.0, params_.mean_speed_mps);
}

void WindField::Step(double dt_s) {
  TALON_SIM_CHECK(dt_s >= 0.0);
  if (dt_s > 0.0) {
    const double a = std::exp(-dt_s / CorrelationTime_s());
    const double innovation = std::sqrt(1.0 - a * a);
    const Eigen::Vector3d sigma(params_.gust_std_mps, params_.gust_std_mps,
                                params_.vertical_gust_std_mps);
    for (int axis = 0; axis < 3; ++axis) {
      gust_local_(axis) = a * gust_local_(axis) + sigma(axis) * innovation * unit_normal_(noise_);
    }
  }
  const double c = std::cos(params_.direction_rad);
  const double s = std::sin(params_.direction_rad);
  gust_W_ = Eigen::Vector3d(c * gust_local_.x() - s * gust_local_.y(),
                            s * gust_local_.x() + c * gust_local_.y(), gust_local_.z());
}

}  // namespace talon::sim
