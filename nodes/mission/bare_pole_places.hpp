#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "control/safety/pole_clearance.hpp"

namespace talon::nodes {

/// Where a balloon's pole may stand once the balloon is gone. A balloon is seen where the wind
/// has blown it: its pole leans, its base upwind of it. Freed of the balloon's drag the pole
/// springs upright over its base, and a pole that held its top top_z_m up at a horizontal
/// distance d from its base is sqrt(top_z_m^2 + d^2) long: standing, it is that tall, taller
/// than the balloon was seen. Returns the balloon's own place at top_z_m, then points every
/// step_m upwind (against downwind_W, a unit vector) out to max_lean_m, each as tall as a pole
/// with its base there; just the first without a wind direction.
std::vector<control::PoleObstacle> BarePolePlaces(const Eigen::Vector2d& p_W_seen, double top_z_m,
                                                  const std::optional<Eigen::Vector2d>& downwind_W,
                                                  double step_m, double max_lean_m);

}  // namespace talon::nodes
