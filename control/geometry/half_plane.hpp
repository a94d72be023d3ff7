#pragma once

#include <Eigen/Core>

namespace talon::control {

/// The set of horizontal world points p_W with normal_W . p_W <= offset_m. normal_W is a unit
/// vector pointing out of the set, so offset_m - normal_W . p_W is the distance inside
/// (negative outside). A convex polygon is the intersection of its edges' half-planes; the
/// later Voronoi partition among UAVs is a polygon clipped by bisector half-planes.
struct HalfPlane {
  Eigen::Vector2d normal_W = Eigen::Vector2d::UnitX();
  double offset_m = 0.0;

  /// Signed distance of p_W inside the boundary line: positive inside, negative outside.
  double DistanceInside(const Eigen::Vector2d& p_W) const { return offset_m - normal_W.dot(p_W); }

  /// The half-plane {p : normal_W . (p - p_W) <= 0} bounded by the line through p_W.
  static HalfPlane Through(const Eigen::Vector2d& p_W, const Eigen::Vector2d& normal_W) {
    const Eigen::Vector2d unit = normal_W.normalized();
    return HalfPlane{unit, unit.dot(p_W)};
  }
};

}  // namespace talon::control
