#include "control/guidance/go_to_point.hpp"

#include <algorithm>
#include <cmath>

#include "control/common/require.hpp"

namespace talon::control {

Eigen::Vector3d GoToPointVelocity_W(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& p_W_goal,
                                    double speed_max_m_s, double accel_max_m_s2) {
  TALON_CONTROL_REQUIRE(p_WB.allFinite() && p_W_goal.allFinite(), "points must be finite");
  TALON_CONTROL_REQUIRE(speed_max_m_s > 0.0 && accel_max_m_s2 > 0.0,
                        "speed and acceleration limits must be positive");
  const Eigen::Vector3d to_goal = p_W_goal - p_WB;
  const double distance_m = to_goal.norm();
  if (distance_m <= 1e-9) return Eigen::Vector3d::Zero();
  const double speed = std::min(speed_max_m_s, std::sqrt(2.0 * accel_max_m_s2 * distance_m));
  return to_goal * (speed / distance_m);
}

}  // namespace talon::control
