#pragma once

#include <Eigen/Core>

namespace talon::control {

/// Velocity that flies straight to p_W_goal and stops there: speed
/// min(speed_max, sqrt(2 * accel_max * distance)), the fastest from which braking at
/// accel_max still stops at the goal. Zero at the goal. Throws std::invalid_argument on
/// non-finite points or non-positive limits.
Eigen::Vector3d GoToPointVelocity_W(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& p_W_goal,
                                    double speed_max_m_s, double accel_max_m_s2);

}  // namespace talon::control
