#include <cmath>
#include <numbers>

#include "control/frames/angles.hpp"
#include "control/frames/attitude.hpp"
#include "control/frames/gimbal_angles.hpp"

namespace talon::control {

double WrapAngle(double angle_rad) {
  const double two_pi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle_rad + std::numbers::pi, two_pi);
  if (wrapped < 0.0) wrapped += two_pi;
  return wrapped - std::numbers::pi;
}

Rotation<World, Body> Attitude::R_WB() const {
  const Eigen::Matrix3d matrix = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
  return Rotation<World, Body>(matrix);
}

double Attitude::YawOf(const Rotation<World, Body>& R_WB) {
  const Eigen::Vector3d x_B_W = R_WB.matrix().col(0);
  if (std::hypot(x_B_W.x(), x_B_W.y()) < 1e-9) return 0.0;
  return std::atan2(x_B_W.y(), x_B_W.x());
}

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
