#pragma once

#include "control/frames/rotation.hpp"

namespace talon::control {

/// Body attitude as Z-Y-X Euler angles in ENU / FLU conventions (REP 103):
/// R_WB = Rz(yaw) * Ry(pitch) * Rx(roll). Yaw is the heading of body x, counter-clockwise
/// from east; with y pointing left, a positive pitch puts the nose down.
struct Attitude {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;

  /// The body-to-world rotation these angles describe.
  Rotation<World, Body> R_WB() const;

  /// Heading of body x projected on the horizontal plane, counter-clockwise from east.
  /// Well defined unless body x points straight up or down, where it returns 0.
  static double YawOf(const Rotation<World, Body>& R_WB);
};

}  // namespace talon::control
