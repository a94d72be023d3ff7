#pragma once

#include <Eigen/Core>

namespace talon::sim {

/// The frame a velocity command is expressed in, as DJI's SDK offers them.
enum class CommandFrame {
  kWorld,  ///< World ENU: x east, y north, z up.
  /// Levelled body frame: x forward along the heading, y left, z up. Like DJI's body
  /// frame it ignores roll and pitch, so a forward command never asks for a climb.
  kBody,
};

/// What the mission asks of the autopilot: a velocity and a yaw rate.
struct VelocityCommand {
  /// Desired velocity, expressed in `frame`.
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  /// Desired yaw rate about world z, counter-clockwise positive.
  double yaw_rate_rad_s = 0.0;
  CommandFrame frame = CommandFrame::kWorld;
};

}  // namespace talon::sim
