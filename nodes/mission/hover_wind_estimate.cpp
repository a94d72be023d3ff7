#include "nodes/mission/hover_wind_estimate.hpp"

#include <algorithm>

namespace talon::nodes {

void HoverWindEstimate::Update(const PoseEstimate& pose, double dt_s) {
  // Climbing or descending straight does not tilt the vehicle; moving sideways does.
  if (!(dt_s > 0.0) || pose.v_WB.head<2>().norm() > params_.max_speed_m_s) return;
  const Eigen::Vector3d thrust_axis_W = pose.q_WB.normalized() * Eigen::Vector3d::UnitZ();
  const double weight = std::min(1.0, dt_s / params_.time_constant_s);
  mean_tilt_W_ += weight * (thrust_axis_W.head<2>() - mean_tilt_W_);
  observed_s_ += dt_s;
}

std::optional<Eigen::Vector2d> HoverWindEstimate::downwind_W() const {
  if (observed_s_ < 0.5 * params_.time_constant_s) return std::nullopt;
  const double tilt = mean_tilt_W_.norm();
  if (tilt < params_.min_tilt_rad) return std::nullopt;
  return -mean_tilt_W_ / tilt;
}

}  // namespace talon::nodes
