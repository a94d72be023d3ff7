#pragma once

#include <Eigen/Core>

#include "sim/colour.hpp"

namespace talon::sim {

/// A thing in the scene that is not a balloon (a ball, a box, a bin, a sign board) that the
/// camera sees and perception must not mistake for a target. It is drawn only: it does not
/// collide.
struct DistractorSpec {
  /// kSphere: a ball of diameter size_m. kBox: size_m x size_m x height_m. kCylinder: upright,
  /// diameter size_m, height_m tall. kPanel: a board size_m wide, height_m tall, 3 cm thick,
  /// facing yaw_rad.
  enum class Shape { kSphere, kBox, kCylinder, kPanel };
  Shape shape = Shape::kSphere;
  /// Centre of the object.
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double size_m = 0.5;
  /// Height of a box, cylinder or panel; 0: size_m.
  double height_m = 0.0;
  /// Turn about the vertical, counter-clockwise from east (box, panel).
  double yaw_rad = 0.0;
  Colour colour{240, 240, 240};

  double Height_m() const { return height_m > 0.0 ? height_m : size_m; }
};

}  // namespace talon::sim
