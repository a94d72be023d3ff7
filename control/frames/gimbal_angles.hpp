#pragma once

#include "control/frames/rotation.hpp"

namespace talon::control {

/// A two-axis gimbal between body and camera. At zero angles the optical axis (camera z)
/// looks along body x with image right along body -y and image down along body -z.
/// The gimbal first yaws about body z (positive turns the view left), then tilts about the
/// yawed left axis (positive tilts the view down): R_BC = Rz(yaw) * Ry(pitch_down) * R_BC0.
/// This is the reference design's R2 (camera to body); R1 is `Attitude::R_WB()`.
struct GimbalAngles {
  double pitch_down_rad = 0.0;
  double yaw_left_rad = 0.0;

  /// The camera-to-body rotation these angles describe.
  Rotation<Body, Camera> R_BC() const;
};

}  // namespace talon::control
