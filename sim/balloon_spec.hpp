#pragma once

#include <Eigen/Core>

#include "sim/colour.hpp"

namespace talon::sim {

/// Immutable description of one balloon on its pole. The pole stands on the ground at
/// p_W_base and reaches up to the balloon's bottom; the balloon's centre is at height_m.
/// The pole flexes at its base: a universal joint whose stops act as a torsional spring
/// (stiffness, damping) per axis.
struct BalloonSpec {
  int id = 0;
  /// Foot of the pole on the ground (z is ignored: the ground is z = 0).
  Eigen::Vector2d p_W_base = Eigen::Vector2d::Zero();
  /// Height of the balloon's centre above the ground.
  double height_m = 2.5;
  double diameter_m = 0.45;
  Colour colour{30, 160, 60};
  double pole_radius_m = 0.01;
  double pole_mass_kg = 0.3;
  /// Balloon skin plus the added mass of the air it drags along.
  double balloon_mass_kg = 0.05;
  double stiffness_Nm_per_rad = 16.0;
  double damping_Nms_per_rad = 0.3;
  double drag_coefficient = 0.47;
  /// The spike's tip bursts the skin only when it closes on the balloon faster than this
  /// (along the contact normal); slower, or with the shaft or airframe, it pushes the
  /// balloon on its pole.
  double pop_speed_m_s = 0.4;

  double radius_m() const { return 0.5 * diameter_m; }
  double pole_length_m() const { return height_m - radius_m(); }
};

}  // namespace talon::sim
