#include "nodes/leaves/fly_through.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bt/core/port_info.hpp"
#include "control/frames/angles.hpp"
#include "control/frames/attitude.hpp"
#include "control/guidance/yaw_controller.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {
namespace {

double HorizontalBearing_rad(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) {
  const Eigen::Vector3d d = to_W - from_W;
  return std::atan2(d.y(), d.x());
}

}  // namespace

bt::PortList FlyThrough::Ports() {
  return {
      bt::InputPort<int>("target", "the balloon to fly through"),
      bt::InputPort<double>("speed_m_s", "2.5",
                            "speed along the line, until brake_m_s2 slows it to "
                            "through_speed_m_s (held through the balloon with brake_m_s2 0)")
          .Positive(),
      bt::InputPort<double>("aim_above_m", "0.0",
                            "aim the spike's tip this far above the balloon's centre (a "
                            "pull_up_before_m further out than the balloon's radius lifts it "
                            "more by the touch)")
          .AtLeast(-1.0)
          .AtMost(1.0),
      bt::InputPort<double>("commit_distance_m", "1.0",
                            "the tip this close to the aim point (horizontally), the line is "
                            "frozen: the camera loses the balloon close in, and its gates no "
                            "longer apply")
          .Positive(),
      bt::InputPort<double>("max_below_aim_m", "0.2",
                            "the tip further below the aim point than this where the line is "
                            "frozen aborts: the spike would pass under the balloon (0.225 m in "
                            "radius) into its pole. Above it, the tip passes over the top and "
                            "the climb clears the pole: a miss that Revisit and ConfirmPopped "
                            "tell, not an abort")
          .Positive(),
      bt::InputPort<double>("cross_track_gain_per_s", "2.0",
                            "once the line is frozen, the tip's distance off it is closed with "
                            "this gain: the wind pushes the vehicle off in the last metre")
          .NonNegative(),
      bt::InputPort<double>("height_gain_per_s", "2.0",
                            "until the climb, the tip's height is held on the aim point's with "
                            "this gain: the line is flown level, for a vehicle still sinking "
                            "when it passes the balloon cannot climb over the pole in time")
          .Positive(),
      bt::InputPort<double>("max_descent_m_s", "1.0",
                            "the height hold descends no faster than this (and climbs no faster "
                            "than climb_m_s)")
          .Positive(),
      bt::InputPort<double>("pull_up_before_m", "0.5",
                            "the climb starts when the tip is this far short of the aim point "
                            "along the line (0: as it reaches the centre). A climb builds up "
                            "slowly (2 m/s2 at most on the default airframe, 0.15 m in its "
                            "first 0.4 s) and the freed pole's top is back at its full height, "
                            "higher than the leaning balloon was, within half a second of the "
                            "pop: started half a metre out, the climb is under way as the tip "
                            "meets the balloon's skin. Braked, the airframe stops short of the "
                            "pole and the climb lifts it clear of the pole's top; with "
                            "brake_m_s2 0 it must rise over the pole, 1 m or more gives it the "
                            "time")
          .NonNegative(),
      bt::InputPort<double>("climb_m_s", "2.0",
                            "climb rate from the pull-up on, so that the airframe clears the "
                            "pole's top as the freed pole springs upright; also the height "
                            "hold's fastest climb")
          .NonNegative(),
      bt::InputPort<double>("climb_height_m", "1.0",
                            "the climb stops with the tip this far above the aim point: the "
                            "pole's top is about 0.25 m under the balloon's centre and the "
                            "airframe 0.3 m deep under the spike")
          .NonNegative(),
      bt::InputPort<double>("overshoot_m", "0.3",
                            "fly on this far past the aim point (the tip's horizontal distance) "
                            "before succeeding, so the tip passes through the balloon (0.225 m "
                            "in radius); braked, the tip stops here, the airframe's front "
                            "(1 m behind the tip) 0.7 m short of where the balloon was, room "
                            "for a leaning pole that springs upright as it is freed. A dash "
                            "whose end could not stop inside the geofence is not flown")
          .NonNegative(),
      bt::InputPort<double>("through_speed_m_s", "1.1",
                            "the tip's speed from steady_before_m short of the aim point to it, "
                            "unless the stop at overshoot_m asks for less (from sqrt(2 x "
                            "brake_m_s2 x overshoot_m) at the aim point, 1.1 m/s by default): "
                            "steady, so the body is level as the tip meets the balloon (the "
                            "tip is held at the aim point's height as it stands with the body "
                            "level; a braking pitch would lift it 1.75 m ahead). A balloon "
                            "bursts above 0.4 m/s")
          .Positive(),
      bt::InputPort<double>("steady_before_m", "1.0",
                            "through_speed_m_s is reached this far short of the aim point")
          .NonNegative(),
      bt::InputPort<double>("brake_m_s2", "2.0",
                            "deceleration from speed_m_s to through_speed_m_s, and from it to "
                            "the stop at overshoot_m past the aim point, so the airframe never "
                            "reaches the pole. 0: no braking, the CTU dash at speed_m_s "
                            "through the balloon and over its pole (then pull_up_before_m "
                            "1 m or more)")
          .NonNegative(),
      bt::InputPort<double>("max_heading_error_deg", "30",
                            "until the line is frozen, a heading (the yaw, against the bearing "
                            "from the body) or a course (the velocity, against the bearing from "
                            "the tip, which the line is flown along) further than this from "
                            "the target aborts the attack")
          .AtLeast(0.0)
          .AtMost(180.0),
      bt::InputPort<double>("course_settle_s", "1.0",
                            "the course is judged only this long after the start: the vehicle "
                            "may still be moving as the node before left it")
          .NonNegative(),
      bt::InputPort<double>("min_course_speed_m_s", "0.5",
                            "the course is judged only at this horizontal speed or more")
          .NonNegative(),
      bt::InputPort<double>("min_inside_arena_m", "1.0",
                            "a target believed outside the arena, or closer to its nets than "
                            "this, aborts the attack: a detection beyond the nets")
          .AtLeast(-10.0)
          .AtMost(20.0),
      bt::InputPort<double>("max_wind_m_s", "2.0",
                            "with the estimated wind this strong or more the attack is not "
                            "started (FAILURE): the pole it bends springs "
                            "back further and higher than the climb clears; a Fallback to "
                            "ApproachWhileInFrame takes such a balloon (0: any wind)")
          .NonNegative(),
      bt::InputPort<double>("lost_timeout_s", "0.5",
                            "out of frame this long before the line is frozen is lost")
          .Positive(),
      bt::InputPort<double>("timeout_s", "20", "fail if the attack takes longer").Positive()};
}

FlyThrough::FlyThrough(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      target_(config, "target"),
      speed_m_s_(config, "speed_m_s"),
      aim_above_m_(config, "aim_above_m"),
      commit_distance_m_(config, "commit_distance_m"),
      max_below_aim_m_(config, "max_below_aim_m"),
      cross_track_gain_per_s_(config, "cross_track_gain_per_s"),
      height_gain_per_s_(config, "height_gain_per_s"),
      max_descent_m_s_(config, "max_descent_m_s"),
      pull_up_before_m_(config, "pull_up_before_m"),
      climb_m_s_(config, "climb_m_s"),
      climb_height_m_(config, "climb_height_m"),
      overshoot_m_(config, "overshoot_m"),
      through_speed_m_s_(config, "through_speed_m_s"),
      steady_before_m_(config, "steady_before_m"),
      brake_m_s2_(config, "brake_m_s2"),
      max_heading_error_deg_(config, "max_heading_error_deg"),
      course_settle_s_(config, "course_settle_s"),
      min_course_speed_m_s_(config, "min_course_speed_m_s"),
      min_inside_arena_m_(config, "min_inside_arena_m"),
      max_wind_m_s_(config, "max_wind_m_s"),
      lost_timeout_s_(config, "lost_timeout_s"),
      timeout_s_(config, "timeout_s") {}

double FlyThrough::HoldHeight_m_s(const Eigen::Vector3d& p_WS, const Eigen::Vector3d& p_WG) const {
  return std::clamp(height_gain_per_s_.Get() * (p_WG.z() - p_WS.z()), -max_descent_m_s_.Get(),
                    climb_m_s_.Get());
}

double FlyThrough::AlongSpeed_m_s(double along_m) const {
  const double speed_m_s = speed_m_s_.Get();
  const double brake_m_s2 = brake_m_s2_.Get();
  if (brake_m_s2 <= 0.0) return speed_m_s;
  const double through_m_s = std::min(through_speed_m_s_.Get(), speed_m_s);
  const double to_steady_m = std::max(0.0, -steady_before_m_.Get() - along_m);
  const double to_stop_m = std::max(0.0, overshoot_m_.Get() - along_m);
  const double v_m_s =
      std::min({speed_m_s, std::sqrt(through_m_s * through_m_s + 2.0 * brake_m_s2 * to_steady_m),
                std::sqrt(2.0 * brake_m_s2 * to_stop_m)});
  // A floor, so that the stop is reached: a headwind the velocity loop lags behind, or the
  // geofence capping the command, would otherwise hold the tip short of it until timeout_s.
  constexpr double kCreepSpeed_m_s = 0.3;
  return std::max(v_m_s, std::min(kCreepSpeed_m_s, through_m_s));
}

Eigen::Vector3d FlyThrough::AimPoint_W(const BelievedBalloon& target) const {
  return target.p_W + Eigen::Vector3d(0.0, 0.0, aim_above_m_.Get());
}

std::string FlyThrough::GateFailure(const MissionContext& mission, const BelievedBalloon& target,
                                    const Eigen::Vector3d& p_WS, const Eigen::Vector3d& p_WG,
                                    const Eigen::Vector2d& line_W) const {
  char reason[160];
  if (target.refuted) {
    return "the depth camera found the target further off than a balloon: clutter";
  }
  const double inside_m = mission.setup().arena.SignedDistance_m(target.p_W.head<2>());
  if (!(inside_m >= min_inside_arena_m_.Get())) {
    if (inside_m < 0.0) {
      std::snprintf(reason, sizeof reason, "the target is believed %.2f m outside the arena",
                    -inside_m);
    } else {
      std::snprintf(reason, sizeof reason,
                    "the target is believed %.2f m inside the arena, less than "
                    "min_inside_arena_m (%.2f)",
                    inside_m, min_inside_arena_m_.Get());
    }
    return reason;
  }
  const control::UavState state = mission.state();
  // Where the body is at the dash's end, and how fast: it must be able to stop inside.
  const double tip_ahead_m = mission.description().p_BS.head<2>().norm();
  const Eigen::Vector2d end_xy = p_WG.head<2>() + (overshoot_m_.Get() - tip_ahead_m) * line_W;
  Eigen::Vector3d v_end = Eigen::Vector3d::Zero();
  v_end.head<2>() = AlongSpeed_m_s(overshoot_m_.Get()) * line_W;
  if (!mission.geofence().IsSafe(Eigen::Vector3d(end_xy.x(), end_xy.y(), state.p_WB.z()), v_end)) {
    return "the dash's end could not stop inside the geofence: the target is too near the nets "
           "to fly through";
  }
  const double max_rad = control::DegToRad(max_heading_error_deg_.Get());
  const double heading_error_rad = std::abs(control::WrapAngle(
      HorizontalBearing_rad(state.p_WB, p_WG) - control::Attitude::YawOf(state.R_WB)));
  if (!(heading_error_rad <= max_rad)) {
    std::snprintf(reason, sizeof reason,
                  "heading %.0f deg off the target's bearing, past max_heading_error_deg",
                  control::RadToDeg(heading_error_rad));
    return reason;
  }
  const Eigen::Vector2d v_xy = state.v_WB.head<2>();
  if (now_s() - start_s_ >= course_settle_s_.Get() && v_xy.norm() >= min_course_speed_m_s_.Get() &&
      v_xy.norm() > 1e-6) {
    const double course_error_rad = std::abs(
        control::WrapAngle(HorizontalBearing_rad(p_WS, p_WG) - std::atan2(v_xy.y(), v_xy.x())));
    if (!(course_error_rad <= max_rad)) {
      std::snprintf(reason, sizeof reason,
                    "course %.0f deg off the target's bearing, past max_heading_error_deg",
                    control::RadToDeg(course_error_rad));
      return reason;
    }
  }
  return {};
}

bt::NodeStatus FlyThrough::OnStart() {
  MissionContext& mission = MissionOf(*this);
  const BelievedBalloon& target = TargetOf(mission, target_.Get());
  if (!target.in_view) {
    SetFailureReason("the target is not in view");
    return bt::NodeStatus::kFailure;
  }
  const double wind_m_s = mission.wind().wind_W_m_s().norm();
  if (max_wind_m_s_.Get() > 0.0 && wind_m_s >= max_wind_m_s_.Get()) {
    char reason[96];
    std::snprintf(reason, sizeof reason, "the estimated wind, %.1f m/s, is at max_wind_m_s or more",
                  wind_m_s);
    SetFailureReason(reason);
    return bt::NodeStatus::kFailure;
  }
  mission.SetCurrentTarget(target.id);
  start_s_ = now_s();
  attempt_counted_ = false;
  frozen_p_WG_.reset();
  climbing_ = false;
  return OnRunning();
}

bt::NodeStatus FlyThrough::OnRunning() {
  MissionContext& mission = MissionOf(*this);
  BelievedBalloon& target = TargetOf(mission, target_.Get());
  const control::UavState state = mission.state();
  const double yaw_rad = control::Attitude::YawOf(state.R_WB);
  // The tip where it is with the body level, as it is flown steady through the balloon: the
  // pitch of a speed change swings a tip 1.75 m ahead up or down by a few tenths of a metre,
  // and a height hold chasing that swing sinks the airframe under the pole's top.
  const Eigen::Vector3d p_WS = state.p_WB + Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                                                mission.description().p_BS;
  const Eigen::Vector2d heading_W(std::cos(yaw_rad), std::sin(yaw_rad));

  if (!frozen_p_WG_) {
    const Eigen::Vector3d p_WG = AimPoint_W(target);
    const Eigen::Vector2d to_aim_xy = (p_WG - p_WS).head<2>();
    line_W_ = to_aim_xy.norm() > 1e-6 ? Eigen::Vector2d(to_aim_xy.normalized()) : heading_W;
    if (const std::string failure = GateFailure(mission, target, p_WS, p_WG, line_W_);
        !failure.empty()) {
      SetFailureReason(failure);
      return bt::NodeStatus::kFailure;
    }
    if (!target.in_view && now_s() - target.last_seen_s >= lost_timeout_s_.Get()) {
      char reason[96];
      std::snprintf(reason, sizeof reason, "lost the target with the tip %.1f m from it",
                    to_aim_xy.norm());
      SetFailureReason(reason);
      return bt::NodeStatus::kFailure;
    }
    if (to_aim_xy.norm() <= commit_distance_m_.Get()) {
      const double below_m = p_WG.z() - p_WS.z();
      if (!climbing_ && !(below_m <= max_below_aim_m_.Get())) {
        char reason[128];
        std::snprintf(reason, sizeof reason,
                      "the tip is %.2f m below the aim point where the line is frozen, past "
                      "max_below_aim_m",
                      below_m);
        SetFailureReason(reason);
        return bt::NodeStatus::kFailure;
      }
      frozen_p_WG_ = p_WG;
    }
    aim_p_WG_ = p_WG;
  }
  if (!attempt_counted_) {
    // Counted once the gates let the attack begin: one that never flew is no attempt.
    ++target.attempts;
    mission.RecordApproach(target.id, target.p_W);
    attempt_counted_ = true;
  }

  const Eigen::Vector3d p_GS_W = p_WS - aim_p_WG_;
  const double along_m = p_GS_W.head<2>().dot(line_W_);
  if (frozen_p_WG_ && along_m >= overshoot_m_.Get()) return bt::NodeStatus::kSuccess;
  if (along_m >= -pull_up_before_m_.Get()) climbing_ = true;
  control::VelocityCommand command;
  command.v_WB.head<2>() = AlongSpeed_m_s(along_m) * line_W_;
  if (frozen_p_WG_ && along_m < 0.0) {
    const Eigen::Vector2d across_W(-line_W_.y(), line_W_.x());
    command.v_WB.head<2>() -=
        cross_track_gain_per_s_.Get() * p_GS_W.head<2>().dot(across_W) * across_W;
  }
  if (!climbing_) {
    command.v_WB.z() = HoldHeight_m_s(p_WS, aim_p_WG_);
  } else if (p_GS_W.z() < climb_height_m_.Get()) {
    command.v_WB.z() = climb_m_s_.Get();
  }
  if (!frozen_p_WG_) {
    command.yaw_rate_rad_s =
        control::YawController{}.Command(yaw_rad, HorizontalBearing_rad(state.p_WB, aim_p_WG_));
  }

  if (now_s() - start_s_ >= timeout_s_.Get()) {
    SetFailureReason("the attack took longer than timeout_s");
    return bt::NodeStatus::kFailure;
  }
  mission.Command(command);
  mission.SetCurrentTarget(target.id);
  mission.SetApproaching(true);
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
