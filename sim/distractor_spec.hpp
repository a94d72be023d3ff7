#pragma once

#include <Eigen/Core>

#include "sim/colour.hpp"

namespace talon::sim {

/// A thing in the scene that is not a balloon (a white ball, a coloured box, a sign) that
/// the camera sees and perception must not mistake for a target. It is drawn only: it does
/// not collide.
struct DistractorSpec {
  enum class Shape { kSphere, kBox };
  Shape shape = Shape::kSphere;
  /// Centre of the object.
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  /// Diameter of a sphere, edge of a cube.
  double size_m = 0.5;
  Colour colour{240, 240, 240};
};

}  // namespace talon::sim
