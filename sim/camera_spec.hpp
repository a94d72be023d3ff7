#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace talon::sim {

/// Immutable description of one camera on a UAV. The camera frame C is x right, y down,
/// z forward; at zero pitch its z is the body's x (forward).
struct CameraSpec {
  std::string name = "forward";
  int width_px = 640;
  int height_px = 480;
  double hfov_rad = 1.5707963267948966;  // 90 deg
  double rate_hz = 30.0;
  /// Position of the camera's centre in the body frame.
  Eigen::Vector3d p_BC = Eigen::Vector3d(0.35, 0.0, -0.15);
  /// Tilt of the optical axis below the body's (or, stabilised, the horizon's) forward.
  double pitch_down_rad = 0.0;
  /// On a stabilising gimbal the camera keeps roll and pitch level and follows the body's
  /// yaw; otherwise it is fixed to the body and its horizon follows the attitude.
  bool stabilised = true;
  /// Standard deviation of additive Gaussian pixel noise, in 8-bit grey levels (0: none).
  double noise_std = 0.0;
  /// Blur along the image motion the body's rotation causes during the exposure.
  bool motion_blur = false;
  double exposure_s = 0.01;

  /// Pose of the camera in the world for a body pose X_WB: X_WC = X_WB * X_BC, where a
  /// stabilised camera's X_BC undoes the body's roll and pitch.
  Eigen::Isometry3d X_WC(const Eigen::Isometry3d& X_WB) const;

  /// The forward camera: 640x480, 90 degrees, 30 Hz, on a stabilising gimbal.
  static CameraSpec Forward() { return CameraSpec{}; }
  /// The camera on the manipulator, looking along the spike: fixed to the body, 320x240,
  /// 70 degrees, 15 Hz.
  static CameraSpec Manipulator();
};

}  // namespace talon::sim
