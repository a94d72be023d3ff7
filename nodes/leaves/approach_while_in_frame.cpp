#include "nodes/leaves/approach_while_in_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "bt/core/port_info.hpp"
#include "control/guidance/pixel_direction_guidance.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList ApproachWhileInFrame::Ports() {
  return {
      bt::InputPort<int>("target", "the balloon to intercept"),
      bt::InputPort<double>("speed_m_s", "2.0", "approach speed").Positive(),
      bt::InputPort<double>("terminal_speed_m_s", "0.8", "speed over the last metres").Positive(),
      bt::InputPort<double>("close_range_m", "3.0",
                            "losing the target closer than this ends the approach")
          .Positive(),
      bt::InputPort<double>("pass_range_m", "1.5",
                            "camera-to-balloon range at which the spike has reached it")
          .Positive(),
      bt::InputPort<double>("contact_range_m", "1.75",
                            "camera-to-balloon range from which the spike's tip may be touching "
                            "it (1.65 m on the default airframe, plus the range's error)")
          .Positive(),
      bt::InputPort<double>(
          "max_push_s", "0.4",
          "this long inside contact_range_m without a pop, the tip is pushing "
          "the balloon (it sways away, or the tip glanced): stop, as pass_range_m "
          "does, before the pole is loaded enough to spring back into the vehicle")
          .Positive(),
      bt::InputPort<double>(
          "max_below_centre_m", "0.12",
          "inside floor_range_m, never fly lower than this below the target's "
          "highest sighting from there: lower, the spike passes under the top of "
          "its pole, which rises as a pole bent by the push or the wind straightens")
          .NonNegative(),
      bt::InputPort<double>("floor_range_m", "5.0",
                            "horizontal range to the balloon inside which max_below_centre_m "
                            "applies and its sightings count")
          .NonNegative(),
      bt::InputPort<double>("aim_above_m", "0.12",
                            "aim the spike this far above the balloon's centre, so the body "
                            "passes over the pole's top"),
      bt::InputPort<double>("lost_timeout_s", "0.3", "out of frame this long is lost").Positive(),
      bt::InputPort<double>("max_off_downwind_deg", "100",
                            "in a strong wind, fail rather than close in from further round "
                            "toward upwind than this (the freed pole springs upwind)")
          .AtLeast(0.0)
          .AtMost(180.0),
      bt::InputPort<double>("strong_wind_m_s", "3.0",
                            "estimated wind from which max_off_downwind_deg applies")
          .NonNegative(),
      bt::InputPort<double>("upwind_check_range_m", "4.0",
                            "horizontal range to the balloon inside which the side it is closed "
                            "from is checked (the spike's tip is 1.75 m ahead of the body: the "
                            "pop is a second or two away)")
          .Positive(),
      bt::InputPort<double>("terminal_margin_m", "0.5",
                            "terminal_speed_m_s applies from pass_range_m plus this")
          .NonNegative(),
      bt::InputPort<double>("retreat_speed_m_s", "0.5",
                            "backing away from a pole the approach would hit, this fast")
          .NonNegative(),
      bt::InputPort<double>("retreat_climb_m_s", "1.0", "... and climbing this fast").NonNegative(),
      bt::InputPort<double>("retreat_s", "1.0",
                            "... for this long once the approach is over (popped, passed or "
                            "pushing): a pole freed of its balloon springs upright within a "
                            "second, often toward the vehicle, whose momentum still carries it "
                            "on; a single tick's retreat is undone by the next node's command")
          .NonNegative(),
      bt::InputPort<double>("timeout_s", "25", "fail if the approach takes longer").Positive()};
}

ApproachWhileInFrame::ApproachWhileInFrame(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      target_(config, "target"),
      speed_m_s_(config, "speed_m_s"),
      terminal_speed_m_s_(config, "terminal_speed_m_s"),
      close_range_m_(config, "close_range_m"),
      pass_range_m_(config, "pass_range_m"),
      contact_range_m_(config, "contact_range_m"),
      max_push_s_(config, "max_push_s"),
      max_below_centre_m_(config, "max_below_centre_m"),
      floor_range_m_(config, "floor_range_m"),
      aim_above_m_(config, "aim_above_m"),
      lost_timeout_s_(config, "lost_timeout_s"),
      max_off_downwind_deg_(config, "max_off_downwind_deg"),
      strong_wind_m_s_(config, "strong_wind_m_s"),
      upwind_check_range_m_(config, "upwind_check_range_m"),
      terminal_margin_m_(config, "terminal_margin_m"),
      retreat_speed_m_s_(config, "retreat_speed_m_s"),
      retreat_climb_m_s_(config, "retreat_climb_m_s"),
      retreat_s_(config, "retreat_s"),
      timeout_s_(config, "timeout_s") {}

bt::NodeStatus ApproachWhileInFrame::BeginRetreat(MissionContext& mission) {
  control::VelocityCommand command;
  const Eigen::Vector3d& v_WB = mission.pose().v_WB;
  const Eigen::Vector2d v_xy = v_WB.head<2>();
  if (v_xy.norm() > 1e-3) command.v_WB.head<2>() = -retreat_speed_m_s_.Get() * v_xy.normalized();
  command.v_WB.z() = retreat_climb_m_s_.Get();
  retreat_command_ = command;
  retreat_until_s_ = now_s() + retreat_s_.Get();
  mission.Command(command);
  return retreat_s_.Get() > 0.0 ? bt::NodeStatus::kRunning : bt::NodeStatus::kSuccess;
}

void ApproachWhileInFrame::KeepAboveFloor(const MissionContext& mission) {
  const double floor_z_m = *highest_close_z_m_ - max_below_centre_m_.Get();
  const double below_m = floor_z_m - mission.pose().p_WB.z();
  if (below_m <= 0.0) return;
  // No descent at the floor, the full retreat climb a clearance's depth under it (at the top
  // of the pole when the clearance is the default).
  const double depth = max_below_centre_m_.Get() > 0.0 ? below_m / max_below_centre_m_.Get() : 1.0;
  const double climb_m_s = retreat_climb_m_s_.Get() * std::min(depth, 1.0);
  last_command_.v_WB.z() = std::max(last_command_.v_WB.z(), climb_m_s);
}

bool ApproachWhileInFrame::UpwindOfTarget(const MissionContext& mission,
                                          const BelievedBalloon& target) const {
  // In a moderate wind the pole leans little and the approach drifts little: there the
  // guard would only cost retries, endless by the nets where downwind cannot be reached.
  const Eigen::Vector2d wind_W_m_s = mission.wind().wind_W_m_s();
  if (wind_W_m_s.norm() < std::max(strong_wind_m_s_.Get(), 1e-6)) return false;
  // A wind this strong along the only lane flown so far is told late (its direction is
  // confounded with the drag slope there), but its best estimate already points the right
  // way, and an approach from upwind early in the flight meets the same springing pole.
  const Eigen::Vector2d downwind_W = mission.downwind_W().value_or(wind_W_m_s.normalized());
  // Only close in: further out the pixel law still has room to swing the vehicle back round.
  const Eigen::Vector2d from_target_W = mission.pose().p_WB.head<2>() - target.p_W.head<2>();
  const double horizontal_m = from_target_W.norm();
  if (horizontal_m > upwind_check_range_m_.Get() || horizontal_m < 1e-6) return false;
  const double max_off_rad = max_off_downwind_deg_.Get() * std::numbers::pi / 180.0;
  return from_target_W.dot(downwind_W) < std::cos(max_off_rad) * horizontal_m;
}

bt::NodeStatus ApproachWhileInFrame::OnStart() {
  MissionContext& mission = MissionOf(*this);
  BelievedBalloon& target = TargetOf(mission, target_.Get());
  if (!target.in_view) {
    SetFailureReason("the target is not in view");
    return bt::NodeStatus::kFailure;
  }
  ++target.attempts;
  mission.RecordApproach(target.id, target.p_W);
  mission.SetCurrentTarget(target.id);
  give_up_s_ = now_s() + timeout_s_.Get();
  last_range_m_ = target.range_m;
  last_command_ = {};
  contact_since_s_.reset();
  highest_close_z_m_.reset();
  retreat_until_s_.reset();
  return OnRunning();
}

bt::NodeStatus ApproachWhileInFrame::OnRunning() {
  MissionContext& mission = MissionOf(*this);
  if (retreat_until_s_) {
    if (now_s() >= *retreat_until_s_) return bt::NodeStatus::kSuccess;
    mission.Command(retreat_command_);
    return bt::NodeStatus::kRunning;
  }
  const BelievedBalloon& target = TargetOf(mission, target_.Get());
  const double close_range_m = close_range_m_.Get();
  if (target.refuted) {
    SetFailureReason("the depth camera found the target further off than a balloon: clutter");
    return bt::NodeStatus::kFailure;
  }
  if (target.in_view && UpwindOfTarget(mission, target)) {
    SetFailureReason("came round upwind of the target, where its freed pole would spring");
    return bt::NodeStatus::kFailure;
  }
  if (target.in_view) {
    last_range_m_ = target.range_m;
    if (target.range_m <= pass_range_m_.Get()) {
      return BeginRetreat(mission);
    }
    if (target.range_m > contact_range_m_.Get()) {
      contact_since_s_.reset();
    } else if (!contact_since_s_) {
      contact_since_s_ = now_s();
    } else if (now_s() - *contact_since_s_ >= max_push_s_.Get()) {
      // Revisit and ConfirmPopped tell whether it burst after all; a retry comes in afresh.
      return BeginRetreat(mission);
    }
    const double horizontal_m = (target.p_W - mission.pose().p_WB).head<2>().norm();
    if (horizontal_m <= floor_range_m_.Get()) {
      highest_close_z_m_ = std::max(highest_close_z_m_.value_or(target.p_W.z()), target.p_W.z());
    }
    control::PixelDirectionGuidance::Params params;
    const perception::CameraIntrinsics& camera = mission.camera().intrinsics();
    params.focal_length_px = camera.fx_px;
    params.principal_point_px = Eigen::Vector2d(camera.cx_px, camera.cy_px);
    params.cruise_speed_m_s = speed_m_s_.Get();
    params.terminal_speed_m_s = std::min(terminal_speed_m_s_.Get(), params.cruise_speed_m_s);
    params.terminal_range_m = pass_range_m_.Get() + terminal_margin_m_.Get();
    params.slow_down_range_m = std::max(params.slow_down_range_m, params.terminal_range_m);
    params.p_BC = mission.description().p_BC;
    // Guidance puts p_BS on the balloon's centre; a tip offset that much lower in the body
    // leaves the real tip that much higher (the vehicle flies level).
    params.p_BS = mission.description().p_BS - Eigen::Vector3d(0.0, 0.0, aim_above_m_.Get());
    params.lead_time_max_s = 0.0;  // the pixel's velocity is not tracked here yet
    control::PixelDirectionGuidance::Observation observation;
    // The guidance law is pinhole maths on fx and c: hand it the pixel an ideal pinhole with
    // the camera's fx and c would have seen, the lens's distortion undone.
    observation.pixel_px = mission.camera().UndistortPixel(target.pixel_px);
    observation.range_m = target.range_m;
    last_command_ = control::PixelDirectionGuidance(params)
                        .Compute(mission.state(), mission.R_BC(), observation)
                        .command;
    if (highest_close_z_m_ && horizontal_m <= floor_range_m_.Get()) KeepAboveFloor(mission);
  } else if (last_range_m_ <= close_range_m) {
    // Out of frame close in: popped, or passed; Revisit and ConfirmPopped tell which. A pole
    // freed of its balloon's drag springs back, often toward the vehicle: climb and back off
    // at once rather than coast on.
    return BeginRetreat(mission);
  } else if (now_s() - target.last_seen_s >= lost_timeout_s_.Get()) {
    char reason[96];
    std::snprintf(reason, sizeof reason, "lost the target at %.1f m", last_range_m_);
    SetFailureReason(reason);
    return bt::NodeStatus::kFailure;
  }
  if (now_s() >= give_up_s_) {
    SetFailureReason("the approach took longer than timeout_s");
    return bt::NodeStatus::kFailure;
  }
  mission.Command(last_command_);
  mission.SetApproaching(true);
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
