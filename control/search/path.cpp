#include "control/search/path.hpp"

#include <algorithm>
#include <limits>

#include "control/common/require.hpp"

namespace talon::control {

double Path::SegmentLength_m(int segment) const {
  const auto i = static_cast<size_t>(segment);
  return (p_W[i + 1] - p_W[i]).norm();
}

double Path::Length_m() const {
  double length_m = 0.0;
  for (int i = 0; i < SegmentCount(); ++i)
    length_m += SegmentLength_m(i);
  return length_m;
}

void Path::Validate() const {
  TALON_CONTROL_REQUIRE(p_W.size() >= 2, "a path needs at least 2 waypoints, got " << p_W.size());
  for (size_t i = 0; i < p_W.size(); ++i) {
    TALON_CONTROL_REQUIRE(p_W[i].allFinite(), "path waypoint " << i << " is not finite");
  }
  for (int i = 0; i < SegmentCount(); ++i) {
    TALON_CONTROL_REQUIRE(SegmentLength_m(i) > 1e-9,
                          "path segment " << i << " has zero length (repeated waypoint)");
  }
}

double Path::HorizontalDistance_m(const Eigen::Vector2d& p_W_query) const {
  double best_m = std::numeric_limits<double>::infinity();
  if (p_W.size() == 1) return (p_W[0].head<2>() - p_W_query).norm();
  for (int i = 0; i < SegmentCount(); ++i) {
    const Eigen::Vector2d a = p_W[static_cast<size_t>(i)].head<2>();
    const Eigen::Vector2d ab = p_W[static_cast<size_t>(i) + 1].head<2>() - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p_W_query - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    best_m = std::min(best_m, (a + t * ab - p_W_query).norm());
  }
  return best_m;
}

}  // namespace talon::control
