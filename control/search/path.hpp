#pragma once

#include <Eigen/Core>
#include <vector>

namespace talon::control {

/// A polyline through world waypoints, flown in order. Segment i runs from waypoint i to
/// waypoint i+1.
struct Path {
  std::vector<Eigen::Vector3d> p_W;

  int SegmentCount() const { return p_W.size() < 2 ? 0 : static_cast<int>(p_W.size()) - 1; }
  double SegmentLength_m(int segment) const;
  double Length_m() const;

  /// Throws std::invalid_argument unless there are at least two waypoints, all finite, and
  /// no segment has zero length.
  void Validate() const;

  /// Horizontal distance from p_W to the nearest point of the polyline.
  double HorizontalDistance_m(const Eigen::Vector2d& p_W) const;
};

}  // namespace talon::control
