#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "perception/camera/camera_intrinsics.hpp"

namespace talon::perception {

/// A pinhole camera with radial-tangential distortion. Camera frame C: x right, y down,
/// z forward (optical axis); pixels follow OpenCV (see CameraIntrinsics). Immutable once
/// built; all methods are const and thread-safe.
class PinholeCamera {
 public:
  /// Throws std::invalid_argument with a clear message on bad intrinsics
  /// (see ValidateIntrinsics).
  explicit PinholeCamera(const CameraIntrinsics& intrinsics);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }

  /// Pixel of the point p_CP (camera frame, metres), distortion applied. nullopt when the
  /// point is not in front of the camera (z <= 0). The pixel may lie outside the image:
  /// check IsInImage.
  std::optional<Eigen::Vector2d> ProjectToPixel(const Eigen::Vector3d& p_CP) const;

  /// Pixel of the world point p_WP seen from the camera pose X_WC (camera in world).
  std::optional<Eigen::Vector2d> ProjectWorldPointToPixel(const Eigen::Isometry3d& X_WC,
                                                          const Eigen::Vector3d& p_WP) const;

  /// Unit ray in C through a (distorted, as imaged) pixel: o_C = (x, y, 1) / norm with
  /// (x, y) the undistorted normalised coordinates, i.e. (px, py, f) / norm with px, py
  /// taken from the principal point when there is no distortion.
  Eigen::Vector3d PixelToRay_C(const Eigen::Vector2d& pixel) const;

  /// Undistorted normalised image coordinates (x/z, y/z) of a distorted pixel; inverts the
  /// distortion by Newton iteration.
  Eigen::Vector2d PixelToNormalised(const Eigen::Vector2d& pixel) const;

  /// Where the pixel would be imaged by the ideal (undistorted) pinhole with the same
  /// fx, fy, cx, cy. Identity when there is no distortion.
  Eigen::Vector2d UndistortPixel(const Eigen::Vector2d& pixel) const;

  /// Applies the distortion model to undistorted normalised coordinates.
  Eigen::Vector2d DistortNormalised(const Eigen::Vector2d& xy) const;

  /// True when the pixel lies on the image: -0.5 <= u < width - 0.5, same for v.
  bool IsInImage(const Eigen::Vector2d& pixel) const;

 private:
  CameraIntrinsics intrinsics_;
  bool has_distortion_ = false;
};

}  // namespace talon::perception
