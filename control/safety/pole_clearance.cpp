#include "control/safety/pole_clearance.hpp"

#include <algorithm>
#include <cmath>

#include "control/common/require.hpp"

namespace talon::control {
namespace {

/// Above top + margin by this much or less, a vehicle over a pole may not sink at all: it
/// would cross into the band where the pole counts as an obstacle to go round.
constexpr double kOverflyBand_m = 0.1;

}  // namespace

PoleClearance::PoleClearance(const Params& params) : params_(params) {
  TALON_CONTROL_REQUIRE(params.clearance_m > 0.0 && params.overfly_margin_m >= 0.0 &&
                            params.lookahead_s > 0.0 && params.escape_speed_m_s > 0.0 &&
                            params.climb_speed_m_s > 0.0,
                        "pole clearance parameters must be positive");
}

PoleClearance::Result PoleClearance::Filter(const UavState& state, const VelocityCommand& command,
                                            const std::vector<PoleObstacle>& poles) const {
  Result result{command, false};
  for (const PoleObstacle& pole : poles) {
    const Eigen::Vector2d to_pole = pole.p_W - state.p_WB.head<2>();
    const double distance_m = to_pole.norm();
    const double clearance_m = params_.clearance_m + std::max(pole.extra_clearance_m, 0.0);
    if (state.p_WB.z() > pole.top_z_m + params_.overfly_margin_m) {
      // Over it: no sinking onto it until past. Down to a hand's breadth above top +
      // margin it may sink (an approach over a pole toward a lower balloon), no further
      // within the look-ahead.
      const double floor_z_m = pole.top_z_m + params_.overfly_margin_m + kOverflyBand_m;
      const double least_vz_m_s = -std::max(0.0, state.p_WB.z() - floor_z_m) / params_.lookahead_s;
      if (distance_m < clearance_m && result.command.v_WB.z() < least_vz_m_s) {
        result.command.v_WB.z() = least_vz_m_s;
        result.acted = true;
      }
      continue;
    }
    if (distance_m < 1e-6) continue;
    const Eigen::Vector2d toward = to_pole / distance_m;
    Eigen::Vector2d v = result.command.v_WB.head<2>();
    const Eigen::Vector2d p_ahead = state.p_WB.head<2>() + v * params_.lookahead_s;
    // Closest approach to the pole over the look-ahead segment.
    const Eigen::Vector2d segment = p_ahead - state.p_WB.head<2>();
    const double along = segment.squaredNorm() > 1e-12
                             ? std::clamp(to_pole.dot(segment) / segment.squaredNorm(), 0.0, 1.0)
                             : 0.0;
    const double closest_m = (state.p_WB.head<2>() + along * segment - pole.p_W).norm();
    const double speed_toward = v.dot(toward);
    if (closest_m >= clearance_m && distance_m >= clearance_m) continue;
    if (speed_toward > 0.0) {
      const Eigen::Vector2d tangential = v - speed_toward * toward;
      v = tangential;
      if (tangential.norm() < 0.3) {
        // Head on: step to the side the command already leans to (left when exactly on).
        const Eigen::Vector2d left(-toward.y(), toward.x());
        const double side = tangential.dot(left) >= 0.0 ? 1.0 : -1.0;
        v += side * 0.5 * left;
      }
    }
    if (distance_m < clearance_m) v -= params_.escape_speed_m_s * toward;
    result.command.v_WB.head<2>() = v;
    result.acted = true;
  }
  const double asked_m_s = command.v_WB.head<2>().norm();
  if (result.acted && asked_m_s > 0.3 &&
      result.command.v_WB.head<2>().dot(command.v_WB.head<2>()) < 0.5 * asked_m_s * asked_m_s) {
    result.command.v_WB.z() = std::max(result.command.v_WB.z(), params_.climb_speed_m_s);
  }
  return result;
}

}  // namespace talon::control
