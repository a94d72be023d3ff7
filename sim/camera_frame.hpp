#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>

namespace talon::sim {

/// One rendered image with when (the exposure's time, not its delivery's) and from where it
/// was taken.
struct CameraFrame {
  double time_s = 0.0;
  int uav_index = 0;
  int camera_index = 0;
  std::string camera_name;
  /// 8-bit BGR (OpenCV's order), width x height of the camera.
  cv::Mat image;
  /// Camera pose as the mission believes it: the estimated body pose composed with the
  /// camera's mount and gimbal, X_WC = X_WB_est * X_BC.
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  /// The pose the image was really rendered from, for traces and scoring only.
  Eigen::Isometry3d X_WC_true = Eigen::Isometry3d::Identity();
  /// The exposure time and analogue gain the camera chose (as a real camera reports them).
  double exposure_s = 0.0;
  double gain = 1.0;
};

}  // namespace talon::sim
