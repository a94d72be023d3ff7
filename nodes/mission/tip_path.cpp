#include "nodes/mission/tip_path.hpp"

#include <algorithm>
#include <limits>

namespace talon::nodes {

void TipPath::Add(const Eigen::Vector3d& p_WS) {
  if (!p_WS.allFinite() || points_W_.size() >= kMaxPoints) return;
  if (!points_W_.empty() && (p_WS - points_W_.back()).norm() < kMinStep_m) return;
  points_W_.push_back(p_WS);
}

double TipPath::DistanceTo_m(const Eigen::Vector3d& p_W) const {
  double least_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points_W_.size(); ++i) {
    const Eigen::Vector3d& a = points_W_[i];
    const Eigen::Vector3d b = i + 1 < points_W_.size() ? points_W_[i + 1] : a;
    const Eigen::Vector3d ab = b - a;
    const double length2 = ab.squaredNorm();
    const double along = length2 > 0.0 ? std::clamp((p_W - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    least_m = std::min(least_m, (a + along * ab - p_W).norm());
  }
  return least_m;
}

}  // namespace talon::nodes
