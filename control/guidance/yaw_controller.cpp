#include "control/guidance/yaw_controller.hpp"

#include <algorithm>
#include <cmath>

#include "control/common/require.hpp"
#include "control/frames/angles.hpp"

namespace talon::control {

void YawController::Validate() const {
  TALON_CONTROL_REQUIRE(std::isfinite(gain_1_s) && gain_1_s > 0.0,
                        "yaw gain_1_s must be positive, got " << gain_1_s);
  TALON_CONTROL_REQUIRE(std::isfinite(yaw_rate_max_rad_s) && yaw_rate_max_rad_s > 0.0,
                        "yaw_rate_max_rad_s must be positive, got " << yaw_rate_max_rad_s);
}

double YawController::Command(double yaw_WB_rad, double yaw_WB_desired_rad) const {
  TALON_CONTROL_REQUIRE(std::isfinite(yaw_WB_rad) && std::isfinite(yaw_WB_desired_rad),
                        "yaw must be finite, got " << yaw_WB_rad << " and " << yaw_WB_desired_rad);
  const double error_rad = WrapAngle(yaw_WB_desired_rad - yaw_WB_rad);
  return std::clamp(gain_1_s * error_rad, -yaw_rate_max_rad_s, yaw_rate_max_rad_s);
}

}  // namespace talon::control
