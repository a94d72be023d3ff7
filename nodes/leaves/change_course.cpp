#include "nodes/leaves/change_course.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "bt/core/port_info.hpp"
#include "control/frames/attitude.hpp"
#include "control/guidance/go_to_point.hpp"
#include "control/guidance/yaw_controller.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {
namespace {

/// Seconds at the stand-off point without a sighting that make a belief a ghost, and the
/// approaches it is then charged, so that BalloonInView and SelectTarget give up on it.
constexpr double kGhostAfter_s = 4.0;
constexpr int kGhostPenaltyAttempts = 3;
/// How far from the preferred side an approach may start, and how far toward the vehicle
/// the aim point turns from it, by the wind's estimated speed. The body stands 1.75 m
/// behind the spike's tip: out of the line upwind of the balloon that its freed pole sweeps
/// it is clear. In a moderate wind, starting within 75 degrees keeps it out with 15 to
/// spare for the estimate's error and the approach's drift, and the aim turns 70 (reaching
/// it counts). In a strong wind the balloon, blown about, drags the approach round by 60
/// degrees or more: it starts within 45 degrees, aimed straight downwind (a 6 m/s gusty
/// sweep crashed 2 times in 50 runs with the moderate cone throughout, 5 with the narrow
/// side but the turned aim; ApproachWhileInFrame's upwind guard catches the rest).
struct ApproachCone {
  double on_side_rad;
  double aim_turn_rad;
};
constexpr ApproachCone kModerateWindCone{75.0 * std::numbers::pi / 180.0,
                                         70.0 * std::numbers::pi / 180.0};
constexpr ApproachCone kStrongWindCone{45.0 * std::numbers::pi / 180.0, 0.0};
constexpr double kModerateWind_mps = 4.0;
constexpr double kStrongWind_mps = 6.0;

/// The direction turned toward toward_W by at most max_turn_rad.
Eigen::Vector2d TurnedToward(const Eigen::Vector2d& direction_W, const Eigen::Vector2d& toward_W,
                             double max_turn_rad) {
  if (toward_W.norm() < 1e-6) return direction_W;
  const double turn_rad = std::atan2(
      direction_W.x() * toward_W.y() - direction_W.y() * toward_W.x(), direction_W.dot(toward_W));
  const double clamped_rad = std::clamp(turn_rad, -max_turn_rad, max_turn_rad);
  return Eigen::Rotation2Dd(clamped_rad) * direction_W;
}

ApproachCone ConeFor(const MissionContext& mission) {
  const double wind_mps = mission.wind().wind_W_mps().norm();
  const double strength =
      std::clamp((wind_mps - kModerateWind_mps) / (kStrongWind_mps - kModerateWind_mps), 0.0, 1.0);
  const auto between = [strength](double moderate, double strong) {
    return moderate + strength * (strong - moderate);
  };
  return {between(kModerateWindCone.on_side_rad, kStrongWindCone.on_side_rad),
          between(kModerateWindCone.aim_turn_rad, kStrongWindCone.aim_turn_rad)};
}

}  // namespace

std::optional<ChangeCourse::ApproachSide> ChangeCourse::PreferredSide(const MissionContext& mission,
                                                                      const Eigen::Vector3d& p_WT,
                                                                      double range_m) const {
  const std::optional<Eigen::Vector2d> downwind_W = mission.downwind_W();
  if (!downwind_W || !from_downwind_.Get()) return std::nullopt;
  // Downwind first: a pole freed by the pop springs upwind, away. Across the wind next (it
  // swings along the wind's line, past the vehicle's side), the one nearer the vehicle
  // first. A spot by the nets is no use: the fence would stop the vehicle short of it.
  const Eigen::Vector2d across_W(-downwind_W->y(), downwind_W->x());
  const Eigen::Vector2d to_vehicle_W = mission.pose().p_WB.head<2>() - p_WT.head<2>();
  const Eigen::Vector2d near_across_W = to_vehicle_W.dot(across_W) >= 0.0 ? across_W : -across_W;
  const auto inside_fence = [&](const Eigen::Vector2d& side_W) {
    const Eigen::Vector2d p_W_stand = p_WT.head<2>() + side_W * 0.7 * range_m;
    return mission.geofence().params().area.SignedDistance_m(p_W_stand) >= 1.0;
  };
  for (const Eigen::Vector2d& side_W :
       {*downwind_W, near_across_W, Eigen::Vector2d(-near_across_W)}) {
    const Eigen::Vector2d aim_W = TurnedToward(side_W, to_vehicle_W, ConeFor(mission).aim_turn_rad);
    if (inside_fence(aim_W)) return ApproachSide{side_W, aim_W};
    if (inside_fence(side_W)) return ApproachSide{side_W, side_W};
  }
  return std::nullopt;
}

bt::PortList ChangeCourse::Ports() {
  return {bt::InputPort<int>("target", "the balloon to fly toward"),
          bt::InputPort<double>("range_m", "8.0", "succeed once it is in view within this range")
              .Positive(),
          bt::InputPort<double>("speed_mps", "2.0", "cruise speed").Positive(),
          bt::InputPort<double>("timeout_s", "30", "fail if it is not in view in range by then")
              .Positive(),
          bt::InputPort<bool>("from_downwind", "true",
                              "come at it from downwind when the wind is known, so that its pole, "
                              "freed by the pop, springs away from the vehicle")};
}

ChangeCourse::ChangeCourse(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      target_(config, "target"),
      range_m_(config, "range_m"),
      speed_mps_(config, "speed_mps"),
      timeout_s_(config, "timeout_s"),
      from_downwind_(config, "from_downwind") {}

bt::NodeStatus ChangeCourse::OnStart() {
  give_up_s_ = now_s() + timeout_s_.Get();
  MissionOf(*this).SetCurrentTarget(target_.Get());
  return OnRunning();
}

bt::NodeStatus ChangeCourse::OnRunning() {
  MissionContext& mission = MissionOf(*this);
  const BelievedBalloon& target = TargetOf(mission, target_.Get());
  if (target.popped) {
    SetFailureReason("the target is believed popped");
    return bt::NodeStatus::kFailure;
  }
  if (target.refuted) {
    SetFailureReason("the depth camera found the target further off than a balloon: clutter");
    return bt::NodeStatus::kFailure;
  }
  const double range_m = range_m_.Get();
  const control::UavState state = mission.state();
  const Eigen::Vector3d to_target = target.p_W - state.p_WB;
  const Eigen::Vector2d from_target_xy = -to_target.head<2>();
  const double horizontal_m = from_target_xy.norm();
  double standoff_m = std::min(0.7 * range_m, horizontal_m);
  // Where to stand: downwind of the balloon when the wind is known, else on the line to it.
  Eigen::Vector2d side_W = horizontal_m > 1e-6 ? Eigen::Vector2d(from_target_xy / horizontal_m)
                                               : Eigen::Vector2d::UnitX();
  bool on_the_right_side = true;
  if (const std::optional<ApproachSide> side = PreferredSide(mission, target.p_W, range_m)) {
    side_W = side->aim_W;
    standoff_m = 0.7 * range_m;
    on_the_right_side =
        horizontal_m > 1e-6 && from_target_xy.dot(side->preferred_W) >=
                                   std::cos(ConeFor(mission).on_side_rad) * horizontal_m;
    if (!on_the_right_side) {
      const Eigen::Vector2d p_W_stand = target.p_W.head<2>() + side_W * standoff_m;
      on_the_right_side = (p_W_stand - state.p_WB.head<2>()).norm() <= 1.5;
    }
  }
  // The side is a preference: past half the timeout (the spot downwind unreachable, the
  // balloon hidden from there) any side will do.
  const bool side_waived = now_s() >= give_up_s_ - 0.5 * timeout_s_.Get();
  if (target.in_view && target.range_m <= range_m && (on_the_right_side || side_waived)) {
    return bt::NodeStatus::kSuccess;
  }
  // Standing where it should be seen, facing it, with nothing in view for a while: the
  // belief is a ghost (a mislocated or false detection). Retrying would find nothing again.
  const Eigen::Vector2d p_W_stand = target.p_W.head<2>() + side_W * standoff_m;
  const bool at_stand = (p_W_stand - state.p_WB.head<2>()).norm() <= 1.5;
  if (at_stand && !target.in_view && now_s() - target.last_seen_s > kGhostAfter_s) {
    TargetOf(mission, target_.Get()).attempts += kGhostPenaltyAttempts;
    SetFailureReason("nothing in view at the balloon's believed spot");
    return bt::NodeStatus::kFailure;
  }
  if (now_s() >= give_up_s_) {
    SetFailureReason("the target was not in view within range by the timeout");
    return bt::NodeStatus::kFailure;
  }
  Eigen::Vector3d p_W_goal = target.p_W;
  p_W_goal.head<2>() += side_W * standoff_m;
  p_W_goal.z() = std::clamp(target.p_W.z(), 1.0, mission.geofence().params().z_max_m);
  control::VelocityCommand command;
  command.v_WB = control::GoToPointVelocity_W(state.p_WB, p_W_goal, speed_mps_.Get(), 1.0);
  command.yaw_rate_rad_s = control::YawController{}.Command(
      control::Attitude::YawOf(state.R_WB), std::atan2(to_target.y(), to_target.x()));
  mission.Command(command);
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
