#include "sim/camera_spec.hpp"

#include <cmath>

namespace talon::sim {

Eigen::Isometry3d CameraSpec::X_WC(const Eigen::Isometry3d& X_WB) const {
  // At zero pitch the camera looks along body x: C's axes (x right, y down, z forward) are
  // body -y, -z and x. Pitching down turns about body y, which tips forward towards -z.
  Eigen::Matrix3d R_BC0;
  R_BC0.col(0) = -Eigen::Vector3d::UnitY();
  R_BC0.col(1) = -Eigen::Vector3d::UnitZ();
  R_BC0.col(2) = Eigen::Vector3d::UnitX();
  const Eigen::Matrix3d R_pitch =
      Eigen::AngleAxisd(pitch_down_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.translation() = X_WB * p_BC;
  if (stabilised) {
    const Eigen::Vector3d x_B_W = X_WB.linear().col(0);
    const double yaw_rad = std::atan2(x_B_W.y(), x_B_W.x());
    X_WC.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * R_pitch * R_BC0;
  } else {
    X_WC.linear() = X_WB.linear() * R_pitch * R_BC0;
  }
  return X_WC;
}

CameraSpec CameraSpec::Flawless() const {
  CameraSpec flawless = *this;
  flawless.distortion = {};
  flawless.read_noise_std = 0.0;
  flawless.electrons_per_level = 0.0;
  flawless.motion_blur = false;
  flawless.auto_exposure = false;
  flawless.exposure_s = reference_exposure_s;
  flawless.latency_s = 0.0;
  flawless.drop_probability = 0.0;
  return flawless;
}

CameraSpec CameraSpec::Manipulator() {
  CameraSpec spec;
  spec.name = "manipulator";
  spec.width_px = 320;
  spec.height_px = 240;
  spec.hfov_rad = 1.2217304763960306;  // 70 deg
  spec.rate_hz = 15.0;
  spec.p_BC = Eigen::Vector3d(0.75, 0.0, 0.06);
  spec.stabilised = false;
  return spec;
}

}  // namespace talon::sim
