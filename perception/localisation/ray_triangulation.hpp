#pragma once

#include <Eigen/Core>
#include <optional>

namespace talon::perception {

/// The point nearest, in least squares, to a bundle of rays: sightings of one thing from a
/// moving camera. Seen from a single place a far, large object and a near, small one look
/// alike; seen from two places a baseline apart they do not, as the near one's bearing turns
/// faster. Sums only, so adding a ray is O(1) and the bundle is a few dozen bytes.
class RayTriangulation {
 public:
  /// One sighting: the camera's centre and the direction to the thing, both in W (the
  /// direction need not be unit). A zero or non-finite ray is ignored.
  void Add(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& direction_W);

  int rays() const { return rays_; }
  /// The largest angle between the first ray and any later one: how much parallax there is.
  double span_rad() const { return span_rad_; }

  /// The least-squares point, argmin_p sum |(I - d d^T)(p - c)|^2; nullopt with fewer than
  /// two rays or a span under min_span_rad (too little baseline to tell distances apart).
  std::optional<Eigen::Vector3d> Point_W(double min_span_rad) const;

 private:
  Eigen::Matrix3d normal_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d weighted_origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d first_direction_W_ = Eigen::Vector3d::Zero();
  double span_rad_ = 0.0;
  int rays_ = 0;
};

}  // namespace talon::perception
