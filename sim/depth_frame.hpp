#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace talon::sim {

/// One depth image with when it was exposed and from where the vehicle believed it was taken.
/// Delivered the depth camera's latency after time_s.
struct DepthFrame {
  /// Exposure time.
  double time_s = 0.0;
  int uav_index = 0;
  /// CV_32FC1, z along the optical axis in metres, 0 where invalid (DepthCameraSpec).
  cv::Mat depth_m;
  /// Camera pose as the mission believes it at the exposure: X_WC = X_WB_est * X_BC.
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  /// The pose the image was really rendered from, for traces and scoring only.
  Eigen::Isometry3d X_WC_true = Eigen::Isometry3d::Identity();
};

}  // namespace talon::sim
