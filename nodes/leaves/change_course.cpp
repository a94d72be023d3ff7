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
#include "nodes/team/team_member.hpp"

namespace talon::nodes {
namespace {

/// The direction turned toward toward_W by at most max_turn_rad.
Eigen::Vector2d TurnedToward(const Eigen::Vector2d& direction_W, const Eigen::Vector2d& toward_W,
                             double max_turn_rad) {
  if (toward_W.norm() < 1e-6) return direction_W;
  const double turn_rad = std::atan2(
      direction_W.x() * toward_W.y() - direction_W.y() * toward_W.x(), direction_W.dot(toward_W));
  const double clamped_rad = std::clamp(turn_rad, -max_turn_rad, max_turn_rad);
  return Eigen::Rotation2Dd(clamped_rad) * direction_W;
}

}  // namespace

std::optional<ChangeCourse::ApproachSide> ChangeCourse::PreferredSide(
    const MissionContext& mission, const Eigen::Vector3d& p_WT, double range_m,
    const ApproachCone& cone) const {
  std::optional<Eigen::Vector2d> downwind_W = mission.downwind_W();
  // A light, gusty wind is never told (its direction wanders), yet a gust leans a soft pole
  // as far as a steady wind does, and the estimate follows the gusts: its best guess beats
  // coming from any side.
  const Eigen::Vector2d wind_W_m_s = mission.wind().wind_W_m_s();
  const double untold_m_s = untold_wind_m_s_.Get();
  if (!downwind_W && untold_m_s > 0.0 && wind_W_m_s.norm() >= untold_m_s) {
    downwind_W = wind_W_m_s.normalized();
  }
  if (!downwind_W || !from_downwind_.Get()) return std::nullopt;
  // Downwind first: a pole freed by the pop springs upwind, away. Then round from downwind in
  // side_step_deg steps to across the wind (the freed pole swings along the wind's line, past
  // the vehicle's side), at each step the side nearer the vehicle first: by the nets, the side
  // furthest downwind that the fence leaves. A spot by the nets is no use: the fence would stop
  // the vehicle short of it.
  const Eigen::Vector2d across_W(-downwind_W->y(), downwind_W->x());
  const Eigen::Vector2d to_vehicle_W = mission.pose().p_WB.head<2>() - p_WT.head<2>();
  const double near_sign = to_vehicle_W.dot(across_W) >= 0.0 ? 1.0 : -1.0;
  const double standoff_m = standoff_fraction_.Get() * range_m;
  const double fence_margin_m = fence_margin_m_.Get();
  // With the radio gone nothing keeps the teammates off; they sweep their own cells unseen.
  const control::ConvexPolygon* own_cell = mission.team() != nullptr && alone_in_own_cell_.Get()
                                               ? mission.team()->AloneCell(now_s())
                                               : nullptr;
  const auto inside_fence = [&](const Eigen::Vector2d& side_W) {
    const Eigen::Vector2d p_W_stand = p_WT.head<2>() + side_W * standoff_m;
    return mission.geofence().params().area.SignedDistance_m(p_W_stand) >= fence_margin_m &&
           (own_cell == nullptr || own_cell->Contains(p_W_stand));
  };
  const auto try_side = [&](const Eigen::Vector2d& side_W) -> std::optional<ApproachSide> {
    const Eigen::Vector2d aim_W = TurnedToward(side_W, to_vehicle_W, cone.aim_turn_rad);
    if (inside_fence(aim_W)) return ApproachSide{side_W, aim_W};
    if (inside_fence(side_W)) return ApproachSide{side_W, side_W};
    return std::nullopt;
  };
  if (const std::optional<ApproachSide> side = try_side(*downwind_W)) return side;
  // side_step_deg is in (0, 90]: the last of the steps lands exactly across the wind.
  constexpr double kAcross_deg = 90.0;
  const int steps = static_cast<int>(std::ceil(kAcross_deg / side_step_deg_.Get() - 1e-9));
  for (int step = 1; step <= steps; ++step) {
    const double off_rad =
        std::min(step * side_step_deg_.Get(), kAcross_deg) * std::numbers::pi / 180.0;
    for (const double sign : {near_sign, -near_sign}) {
      const Eigen::Vector2d side_W = Eigen::Rotation2Dd(sign * off_rad) * *downwind_W;
      if (const std::optional<ApproachSide> side = try_side(side_W)) return side;
    }
  }
  return std::nullopt;
}

bt::PortList ChangeCourse::Ports() {
  return {bt::InputPort<int>("target", "the balloon to fly toward"),
          bt::InputPort<double>("range_m", "8.0", "succeed once it is in view within this range")
              .Positive(),
          bt::InputPort<double>("speed_m_s", "2.0", "cruise speed").Positive(),
          bt::InputPort<double>("timeout_s", "30", "fail if it is not in view in range by then")
              .Positive(),
          bt::InputPort<bool>("from_downwind", "true",
                              "come at it from downwind when the wind is known, so that its pole, "
                              "freed by the pop, springs away from the vehicle"),
          bt::InputPort<double>("untold_wind_m_s", "1.0",
                                "with the wind's direction not yet told, its best estimate "
                                "stands for it from this speed (0: never)")
              .NonNegative(),
          bt::InputPort<double>("standoff_fraction", "0.7",
                                "stand this fraction of range_m from the balloon")
              .Above(0.0)
              .AtMost(1.0),
          bt::InputPort<double>("stand_tolerance_m", "1.5",
                                "within this of the stand-off point counts as standing there")
              .Positive(),
          bt::InputPort<double>("fence_margin_m", "1.0",
                                "a side whose stand-off point is not this far inside the fence "
                                "is skipped")
              .NonNegative(),
          bt::InputPort<bool>("alone_in_own_cell", "true",
                              "in a team with the task manager silent (the radio gone), a side "
                              "whose stand-off point lies outside this UAV's own cell of the "
                              "plan is skipped as one outside the fence is: the others sweep "
                              "there unseen"),
          bt::InputPort<double>("side_step_deg", "15",
                                "when the fence leaves no stand downwind, the sides tried next "
                                "step round from downwind by this much, up to across the wind")
              .Above(0.0)
              .AtMost(90.0),
          bt::InputPort<double>("side_waived_after", "0.5",
                                "past this fraction of timeout_s any side will do")
              .AtLeast(0.0)
              .AtMost(1.0),
          bt::InputPort<double>("ghost_after_s", "4.0",
                                "standing there this long with nothing in view makes the belief "
                                "a ghost")
              .Positive(),
          bt::InputPort<int>("ghost_penalty_attempts", "3",
                             "approaches a ghost is charged, so that BalloonInView and "
                             "SelectTarget give up on it")
              .NonNegative(),
          bt::InputPort<double>("moderate_wind_m_s", "4.0",
                                "up to this estimated wind the moderate cone applies")
              .NonNegative(),
          bt::InputPort<double>("strong_wind_m_s", "6.0",
                                "from this estimated wind the strong cone applies (between the "
                                "two, the cone is interpolated)")
              .NonNegative(),
          bt::InputPort<double>("moderate_side_deg", "75",
                                "in a moderate wind, an approach may start this far round from "
                                "the preferred side")
              .AtLeast(0.0)
              .AtMost(180.0),
          bt::InputPort<double>("moderate_aim_turn_deg", "70",
                                "in a moderate wind, the aim point turns this far from the "
                                "preferred side toward the vehicle")
              .AtLeast(0.0)
              .AtMost(180.0),
          bt::InputPort<double>("strong_side_deg", "45",
                                "in a strong wind, the approach starts within this of the "
                                "preferred side")
              .AtLeast(0.0)
              .AtMost(180.0),
          bt::InputPort<double>("strong_aim_turn_deg", "0",
                                "in a strong wind, the aim point's turn toward the vehicle")
              .AtLeast(0.0)
              .AtMost(180.0)};
}

ChangeCourse::ApproachCone ChangeCourse::Cone(const MissionContext& mission) const {
  const double wind_m_s = mission.wind().wind_W_m_s().norm();
  const double moderate_m_s = moderate_wind_m_s_.Get();
  const double strong_m_s = strong_wind_m_s_.Get();
  // A strong threshold at or below the moderate one is a step at the strong one.
  const double strength =
      strong_m_s > moderate_m_s
          ? std::clamp((wind_m_s - moderate_m_s) / (strong_m_s - moderate_m_s), 0.0, 1.0)
          : (wind_m_s >= strong_m_s ? 1.0 : 0.0);
  const auto between = [strength](double moderate_deg, double strong_deg) {
    return (moderate_deg + strength * (strong_deg - moderate_deg)) * std::numbers::pi / 180.0;
  };
  return {between(moderate_side_deg_.Get(), strong_side_deg_.Get()),
          between(moderate_aim_turn_deg_.Get(), strong_aim_turn_deg_.Get())};
}

ChangeCourse::ChangeCourse(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      target_(config, "target"),
      range_m_(config, "range_m"),
      speed_m_s_(config, "speed_m_s"),
      timeout_s_(config, "timeout_s"),
      from_downwind_(config, "from_downwind"),
      untold_wind_m_s_(config, "untold_wind_m_s"),
      standoff_fraction_(config, "standoff_fraction"),
      stand_tolerance_m_(config, "stand_tolerance_m"),
      fence_margin_m_(config, "fence_margin_m"),
      alone_in_own_cell_(config, "alone_in_own_cell"),
      side_step_deg_(config, "side_step_deg"),
      side_waived_after_(config, "side_waived_after"),
      ghost_after_s_(config, "ghost_after_s"),
      ghost_penalty_attempts_(config, "ghost_penalty_attempts"),
      moderate_wind_m_s_(config, "moderate_wind_m_s"),
      strong_wind_m_s_(config, "strong_wind_m_s"),
      moderate_side_deg_(config, "moderate_side_deg"),
      moderate_aim_turn_deg_(config, "moderate_aim_turn_deg"),
      strong_side_deg_(config, "strong_side_deg"),
      strong_aim_turn_deg_(config, "strong_aim_turn_deg") {}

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
  const double standoff_fraction = standoff_fraction_.Get();
  double standoff_m = std::min(standoff_fraction * range_m, horizontal_m);
  // Where to stand: downwind of the balloon when the wind is known, else on the line to it.
  Eigen::Vector2d side_W = horizontal_m > 1e-6 ? Eigen::Vector2d(from_target_xy / horizontal_m)
                                               : Eigen::Vector2d::UnitX();
  bool on_the_right_side = true;
  const ApproachCone cone = Cone(mission);
  if (const std::optional<ApproachSide> side = PreferredSide(mission, target.p_W, range_m, cone)) {
    side_W = side->aim_W;
    standoff_m = standoff_fraction * range_m;
    on_the_right_side = horizontal_m > 1e-6 && from_target_xy.dot(side->preferred_W) >=
                                                   std::cos(cone.on_side_rad) * horizontal_m;
    if (!on_the_right_side) {
      const Eigen::Vector2d p_W_stand = target.p_W.head<2>() + side_W * standoff_m;
      on_the_right_side = (p_W_stand - state.p_WB.head<2>()).norm() <= stand_tolerance_m_.Get();
    }
  }
  // The side is a preference: late in the timeout (the spot downwind unreachable, the
  // balloon hidden from there) any side will do.
  const bool side_waived =
      now_s() >= give_up_s_ - (1.0 - side_waived_after_.Get()) * timeout_s_.Get();
  if (target.in_view && target.range_m <= range_m && (on_the_right_side || side_waived)) {
    return bt::NodeStatus::kSuccess;
  }
  // Standing where it should be seen, facing it, with nothing in view for a while: the
  // belief is a ghost (a mislocated or false detection). Retrying would find nothing again.
  const Eigen::Vector2d p_W_stand = target.p_W.head<2>() + side_W * standoff_m;
  const bool at_stand = (p_W_stand - state.p_WB.head<2>()).norm() <= stand_tolerance_m_.Get();
  if (at_stand && !target.in_view && now_s() - target.last_seen_s > ghost_after_s_.Get()) {
    TargetOf(mission, target_.Get()).attempts += ghost_penalty_attempts_.Get();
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
  command.v_WB = control::GoToPointVelocity_W(state.p_WB, p_W_goal, speed_m_s_.Get(), 1.0);
  command.yaw_rate_rad_s = control::YawController{}.Command(
      control::Attitude::YawOf(state.R_WB), std::atan2(to_target.y(), to_target.x()));
  mission.Command(command);
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
