#include "control/guidance/revisit_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "control/common/require.hpp"
#include "control/frames/angles.hpp"
#include "control/frames/attitude.hpp"
#include "control/guidance/go_to_point.hpp"

namespace talon::control {

RevisitPlanner::RevisitPlanner(const Params& params) : params_(params) {
  const Params& p = params_;
  TALON_CONTROL_REQUIRE(std::isfinite(p.standoff_m) && p.standoff_m > 0.0,
                        "standoff_m must be positive, got " << p.standoff_m);
  TALON_CONTROL_REQUIRE(!p.altitude_m || std::isfinite(*p.altitude_m),
                        "revisit altitude must be finite");
  TALON_CONTROL_REQUIRE(std::isfinite(p.speed_max_m_s) && p.speed_max_m_s > 0.0,
                        "speed_max_m_s must be positive, got " << p.speed_max_m_s);
  TALON_CONTROL_REQUIRE(std::isfinite(p.accel_max_m_s2) && p.accel_max_m_s2 > 0.0,
                        "accel_max_m_s2 must be positive, got " << p.accel_max_m_s2);
  TALON_CONTROL_REQUIRE(std::isfinite(p.arrive_tolerance_m) && p.arrive_tolerance_m > 0.0 &&
                            std::isfinite(p.yaw_tolerance_rad) && p.yaw_tolerance_rad > 0.0,
                        "arrive and yaw tolerances must be positive");
  TALON_CONTROL_REQUIRE(std::isfinite(p.fence_margin_m) && p.fence_margin_m >= 0.0,
                        "fence_margin_m must be >= 0, got " << p.fence_margin_m);
  TALON_CONTROL_REQUIRE(std::isfinite(p.pole_clearance_m) && p.pole_clearance_m >= 0.0,
                        "pole_clearance_m must be >= 0, got " << p.pole_clearance_m);
  p.yaw.Validate();
}

std::optional<RevisitPlanner::Viewpoint> RevisitPlanner::ComputeViewpoint(
    const Eigen::Vector3d& p_WT, const Eigen::Vector3d& p_WB, const Geofence* fence,
    const std::vector<PoleObstacle>& poles) const {
  TALON_CONTROL_REQUIRE(p_WT.allFinite() && p_WB.allFinite(),
                        "balloon and vehicle positions must be finite");
  Eigen::Vector2d away = (p_WB - p_WT).head<2>();
  // Directly above or below the balloon any side will do; take east for determinism.
  const double base_rad = away.norm() > 1e-6 ? std::atan2(away.y(), away.x()) : 0.0;
  const double z_m = params_.altitude_m ? *params_.altitude_m : p_WT.z();
  const auto clear_of_poles = [&](const Eigen::Vector3d& p_WG) {
    for (const PoleObstacle& pole : poles) {
      if ((pole.p_W - p_WG.head<2>()).norm() < params_.pole_clearance_m) return false;
    }
    return true;
  };
  std::optional<Viewpoint> first_inside;
  constexpr int kSteps = 18;  // 10 degrees each way, to the far side
  for (int step = 0; step <= 2 * kSteps; ++step) {
    const int k = (step + 1) / 2 * (step % 2 == 1 ? 1 : -1);
    const double bearing_rad = base_rad + DegToRad(10.0) * k;
    Viewpoint vp;
    vp.p_WG = Eigen::Vector3d(p_WT.x() + params_.standoff_m * std::cos(bearing_rad),
                              p_WT.y() + params_.standoff_m * std::sin(bearing_rad), z_m);
    vp.yaw_WG_rad = WrapAngle(bearing_rad + std::numbers::pi);
    bool inside = true;
    if (fence) {
      const Geofence::Params& f = fence->params();
      inside = f.area.SignedDistance_m(vp.p_WG.head<2>()) >= params_.fence_margin_m &&
               z_m >= f.z_min_m && z_m <= f.z_max_m;
    }
    if (!inside) continue;
    if (clear_of_poles(vp.p_WG)) return vp;
    if (!first_inside) first_inside = vp;
  }
  return first_inside;
}

RevisitPlanner::Output RevisitPlanner::Command(const UavState& state,
                                               const Viewpoint& viewpoint) const {
  TALON_CONTROL_REQUIRE(
      state.p_WB.allFinite() && viewpoint.p_WG.allFinite() && std::isfinite(viewpoint.yaw_WG_rad),
      "state and viewpoint must be finite");
  Output out;
  const double distance_m = (viewpoint.p_WG - state.p_WB).norm();
  out.command.v_WB = GoToPointVelocity_W(state.p_WB, viewpoint.p_WG, params_.speed_max_m_s,
                                         params_.accel_max_m_s2);
  const double yaw_WB_rad = Attitude::YawOf(state.R_WB);
  out.command.yaw_rate_rad_s = params_.yaw.Command(yaw_WB_rad, viewpoint.yaw_WG_rad);
  out.arrived = distance_m <= params_.arrive_tolerance_m &&
                std::abs(WrapAngle(viewpoint.yaw_WG_rad - yaw_WB_rad)) <= params_.yaw_tolerance_rad;
  return out;
}

}  // namespace talon::control
