#include "control/frames/gimbal_angles.hpp"

namespace talon::control {

Rotation<Body, Camera> GimbalAngles::R_BC() const {
  // Columns are the camera axes expressed in body: x right = -y_B, y down = -z_B,
  // z forward = x_B.
  Eigen::Matrix3d R_BC0;
  R_BC0 << 0.0, 0.0, 1.0,  //
      -1.0, 0.0, 0.0,      //
      0.0, -1.0, 0.0;
  const Eigen::Matrix3d gimbal = (Eigen::AngleAxisd(yaw_left_rad, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(pitch_down_rad, Eigen::Vector3d::UnitY()))
                                     .toRotationMatrix();
  return Rotation<Body, Camera>(gimbal * R_BC0);
}

}  // namespace talon::control
