#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "perception/camera/camera_intrinsics.hpp"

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
  /// The lens, OpenCV's Brown-Conrady model (perception/camera/camera_intrinsics.hpp): the
  /// image is rendered through an ideal pinhole and then distorted, and the same calibration
  /// is handed to perception. The default is a mild wide-angle lens: about 11 % barrel at the
  /// corners of a 90 degree image (45 px at 640 x 480) and decentring terms that move a corner
  /// by under a pixel, as a calibrated M12 lens of this field shows.
  perception::RadialTangentialDistortion distortion{
      .k1 = -0.12, .k2 = 0.03, .p1 = 0.0005, .p2 = 0.0005, .k3 = 0.0};
  /// Sensor noise per channel in 8-bit levels at analogue gain g:
  ///   variance = (g * read_noise_std)^2 + level * g / electrons_per_level,
  /// read noise plus the shot noise of level / g * electrons_per_level electrons.
  double read_noise_std = 1.5;
  /// Electrons per 8-bit level at unit gain (a 10 ke- well over 255 levels); 0: no shot noise.
  double electrons_per_level = 40.0;
  /// Blur along the image motion during the exposure, from the camera's true rotation and
  /// its translation seen at blur_depth_m.
  bool motion_blur = true;
  double blur_depth_m = 10.0;
  /// The exposure at unit gain that records the scene's colours as a scenario gives them
  /// (the camera's sensitivity; see LightingSpec).
  double reference_exposure_s = 0.004;
  /// The first exposure, and the only one when auto exposure is off (gain 1 then).
  double exposure_s = 0.004;
  /// Auto exposure: the exposure time, then the analogue gain, steer the frame's mean level
  /// towards exposure_target, in log space with time constant exposure_time_constant_s.
  bool auto_exposure = true;
  double exposure_target = 110.0;
  double exposure_time_constant_s = 0.3;
  double exposure_min_s = 0.00005;
  double exposure_max_s = 0.02;
  double gain_max = 8.0;
  /// A frame reaches the mission this long after its exposure (stamped with the exposure's
  /// time), or is lost on the way with drop_probability.
  double latency_s = 0.04;
  double drop_probability = 0.02;

  /// Pose of the camera in the world for a body pose X_WB: X_WC = X_WB * X_BC, where a
  /// stabilised camera's X_BC undoes the body's roll and pitch.
  Eigen::Isometry3d X_WC(const Eigen::Isometry3d& X_WB) const;

  /// This camera with every flaw off: no distortion, noise, blur, exposure control, latency
  /// or loss (geometry tests, and the ideal image a flawed one is compared with).
  CameraSpec Flawless() const;

  /// The forward camera: 640x480, 90 degrees, 30 Hz, on a stabilising gimbal.
  static CameraSpec Forward() { return CameraSpec{}; }
  /// The camera on the manipulator, looking along the spike: fixed to the body, 320x240,
  /// 70 degrees, 15 Hz.
  static CameraSpec Manipulator();
};

}  // namespace talon::sim
