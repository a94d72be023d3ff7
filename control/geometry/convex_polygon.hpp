#pragma once

#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "control/geometry/half_plane.hpp"

namespace talon::control {

/// A convex polygon in the horizontal plane of the world frame, corners counter-clockwise.
/// Construction validates (at least three corners, finite, convex, non-zero area), so a
/// ConvexPolygon that exists is usable: search areas, geofences and the later Voronoi cells
/// among UAVs are all of this type.
class ConvexPolygon {
 public:
  /// From corners in either orientation. Repeated and collinear corners are dropped. Throws
  /// std::invalid_argument, naming the corner, when there are fewer than three corners, a
  /// corner is not finite, the polygon is not convex or its area is zero.
  explicit ConvexPolygon(std::vector<Eigen::Vector2d> corners_W);

  /// The axis-aligned box [min_W, max_W]. Throws when it has no area.
  static ConvexPolygon Box(const Eigen::Vector2d& min_W, const Eigen::Vector2d& max_W);
  /// The convex hull of points (Andrew's monotone chain), without collinear or repeated
  /// points, or nullopt when the points span no area (fewer than three distinct, or all on
  /// a line). Throws std::invalid_argument when a point is not finite.
  static std::optional<ConvexPolygon> Hull(std::vector<Eigen::Vector2d> points_W);

  /// Corners, counter-clockwise.
  const std::vector<Eigen::Vector2d>& corners_W() const { return corners_W_; }

  double Area_m2() const;
  Eigen::Vector2d Centroid_W() const;

  /// One half-plane per edge; edge i runs from corner i to corner i+1.
  std::vector<HalfPlane> EdgeHalfPlanes() const;

  /// Distance inside the boundary (positive inside, zero on it). Outside it is the largest
  /// violated edge distance, negative: a lower bound on the true distance, enough to say
  /// how far out a point is.
  double SignedDistance_m(const Eigen::Vector2d& p_W) const;

  /// True when p_W is inside or within tolerance_m outside.
  bool Contains(const Eigen::Vector2d& p_W, double tolerance_m = 1e-9) const;

  /// The part of this polygon inside half_plane, or nullopt when nothing of non-zero area is
  /// left. Clipping a convex polygon keeps it convex.
  std::optional<ConvexPolygon> Clip(const HalfPlane& half_plane) const;

  /// This polygon shrunk by margin_m on every edge (the arena less a margin from the nets).
  /// Throws when the margin leaves nothing.
  ConvexPolygon Inset(double margin_m) const;

  /// Smallest and largest value of direction_W . p over the polygon.
  Eigen::Vector2d ExtentAlong(const Eigen::Vector2d& direction_W) const;

  /// The part of segment a_W -> b_W inside the polygon, in the same direction, or nullopt
  /// when it misses (or only touches) it.
  std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> ClipSegment(
      const Eigen::Vector2d& a_W, const Eigen::Vector2d& b_W) const;

  /// Unit direction of the longest edge (lawn-mower lanes run along it by default).
  Eigen::Vector2d LongestEdgeDirection_W() const;

 private:
  std::vector<Eigen::Vector2d> corners_W_;
};

}  // namespace talon::control
