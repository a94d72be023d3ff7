#include "control/frames/attitude.hpp"

#include <cmath>

namespace talon::control {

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

}  // namespace talon::control
