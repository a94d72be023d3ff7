#pragma once

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "perception/camera/camera_intrinsics.hpp"

namespace talon::perception {

/// A depth image registered to a colour camera, as RealSense's "align depth to colour" gives
/// it: the colour camera's optical centre and axes (at the depth image's own exposure), its
/// own resolution and field of view, an ideal pinhole (any distortion in intrinsics is
/// ignored). depth_m is CV_32FC1, z along the optical axis in metres, 0 (or not finite)
/// where invalid.
struct RegisteredDepth {
  cv::Mat depth_m;
  CameraIntrinsics intrinsics;
  /// The camera's pose at the depth exposure; with the colour image's X_WC it moves what the
  /// colour image saw into the depth image when the camera moved between the two exposures.
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
};

}  // namespace talon::perception
