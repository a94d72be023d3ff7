#include "perception/localisation/ray_triangulation.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace talon::perception {

void RayTriangulation::Add(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& direction_W) {
  const double length = direction_W.norm();
  if (!origin_W.allFinite() || !std::isfinite(length) || length <= 0.0) return;
  const Eigen::Vector3d d = direction_W / length;
  const Eigen::Matrix3d projector = Eigen::Matrix3d::Identity() - d * d.transpose();
  normal_ += projector;
  weighted_origin_ += projector * origin_W;
  if (rays_ == 0) {
    first_direction_W_ = d;
  } else {
    span_rad_ = std::max(span_rad_, std::acos(std::clamp(first_direction_W_.dot(d), -1.0, 1.0)));
  }
  ++rays_;
}

std::optional<Eigen::Vector3d> RayTriangulation::Point_W(double min_span_rad) const {
  if (rays_ < 2 || span_rad_ < min_span_rad || span_rad_ <= 0.0) return std::nullopt;
  const Eigen::LDLT<Eigen::Matrix3d> solver(normal_);
  if (solver.info() != Eigen::Success) return std::nullopt;
  const Eigen::Vector3d p_W = solver.solve(weighted_origin_);
  if (!p_W.allFinite()) return std::nullopt;
  return p_W;
}

}  // namespace talon::perception
