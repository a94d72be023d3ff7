#include "nodes/leaves/confirm_popped.hpp"

#include <cmath>
#include <cstdio>

#include "bt/core/port_info.hpp"
#include "control/frames/attitude.hpp"
#include "control/guidance/yaw_controller.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList ConfirmPopped::Ports() {
  return {bt::InputPort<int>("target", "the balloon to look for"),
          bt::InputPort<int>("frames", "15", "frames with the spot in view to decide").AtLeast(1),
          bt::InputPort<int>("max_seen_frames", "2",
                             "a balloon seen in more of them than this has survived")
              .NonNegative(),
          bt::InputPort<double>("gate_m", "1.0",
                                "a balloon this close to the recorded spot is the target")
              .NonNegative(),
          bt::InputPort<double>("gate_height_m", "0.4",
                                "and no further above or below it than this: a balloon on its "
                                "pole keeps its height (a range error moves a sighting along a "
                                "near-level ray), clutter lower down does not")
              .NonNegative(),
          bt::InputPort<bool>("use_depth", "true",
                              "a surface the depth camera finds at the spot, at the spot's "
                              "range (within the gate), is the balloon still there: it sees "
                              "a balloon the colour detector drops (dark against the sun, or "
                              "merged with another behind it). And a sighting whose surface the "
                              "depth camera measures further off than its size, read as a "
                              "balloon's, puts it is not the balloon: something larger beyond "
                              "the spot (a crate, a box); with no valid depth there it still "
                              "counts"),
          bt::InputPort<double>("max_tip_miss_m", "0.7",
                                "fail at once, nothing to confirm, when since the latest "
                                "approach at the target began the spike's tip has not come "
                                "this close to its estimated centre (in 3-D, by the vehicle's "
                                "estimate): a target that vanished from the view without it "
                                "was clutter or a ghost that dropped out, not a pop, and "
                                "counted popped it would end the hunt a balloon short. The "
                                "balloon's radius (0.225 m) and its estimate's error")
              .NonNegative(),
          bt::InputPort<double>("timeout_s", "8", "fail if the spot cannot be watched by then")
              .Positive()};
}

ConfirmPopped::ConfirmPopped(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      target_(config, "target"),
      frames_(config, "frames"),
      max_seen_frames_(config, "max_seen_frames"),
      gate_m_(config, "gate_m"),
      gate_height_m_(config, "gate_height_m"),
      use_depth_(config, "use_depth"),
      max_tip_miss_m_(config, "max_tip_miss_m"),
      timeout_s_(config, "timeout_s") {}

bt::NodeStatus ConfirmPopped::OnStart() {
  MissionContext& mission = MissionOf(*this);
  const BelievedBalloon& target = TargetOf(mission, target_.Get());
  const double tip_miss_m = mission.TipMissSinceApproach_m(target.id);
  if (!(tip_miss_m <= max_tip_miss_m_.Get())) {
    char reason[128];
    if (std::isfinite(tip_miss_m)) {
      std::snprintf(reason, sizeof reason,
                    "the spike's tip never came within %.2f m of the target (closest %.2f m)",
                    max_tip_miss_m_.Get(), tip_miss_m);
    } else {
      std::snprintf(reason, sizeof reason, "no approach at the target was flown");
    }
    SetFailureReason(reason);
    return bt::NodeStatus::kFailure;
  }
  last_frame_ = mission.frame_count();
  looked_ = 0;
  seen_ = 0;
  give_up_s_ = now_s() + timeout_s_.Get();
  mission.SetCurrentTarget(target_.Get());
  return OnRunning();
}

bt::NodeStatus ConfirmPopped::OnRunning() {
  MissionContext& mission = MissionOf(*this);
  const BelievedBalloon& target = TargetOf(mission, target_.Get());
  if (mission.frame_count() != last_frame_) {
    last_frame_ = mission.frame_count();
    const auto pixel = mission.camera().ProjectWorldPointToPixel(mission.X_WC(), target.p_W);
    if (pixel && mission.camera().IsInImage(*pixel)) {
      ++looked_;
      const bool use_depth = use_depth_.Get();
      bool seen = target.in_view;
      const double gate_m = gate_m_.Get() + 2.0 * target.sigma_m;
      for (const perception::BalloonEstimate& estimate : mission.estimates()) {
        // Only a surface the depth camera measured beyond the spot refutes: a reading with
        // too few valid pixels says nothing (a real D435 drops out on a plain balloon).
        if (use_depth && estimate.depth_refuted && std::isfinite(estimate.depth_refuting_range_m)) {
          continue;
        }
        const Eigen::Vector3d offset_W = estimate.p_WT - target.p_W;
        if (offset_W.norm() <= gate_m && std::abs(offset_W.z()) <= gate_height_m_.Get()) {
          seen = true;
        }
      }
      const std::optional<MissionContext::SpotDepth>& spot = mission.target_spot_depth();
      if (use_depth && spot && spot->target_id == target.id &&
          std::abs(spot->surface_range_m - spot->spot_range_m) <= gate_m) {
        seen = true;
      }
      if (seen) ++seen_;
    }
  }
  if (seen_ > max_seen_frames_.Get()) {
    char reason[96];
    std::snprintf(reason, sizeof reason, "a balloon is still there (seen in %d of %d frames)",
                  seen_, looked_);
    SetFailureReason(reason);
    return bt::NodeStatus::kFailure;
  }
  if (looked_ >= frames_.Get()) return bt::NodeStatus::kSuccess;
  if (now_s() >= give_up_s_) {
    SetFailureReason("the spot was not in view for enough frames by the timeout");
    return bt::NodeStatus::kFailure;
  }
  const control::UavState state = mission.state();
  const Eigen::Vector3d to_target = target.p_W - state.p_WB;
  control::VelocityCommand command;
  command.yaw_rate_rad_s = control::YawController{}.Command(
      control::Attitude::YawOf(state.R_WB), std::atan2(to_target.y(), to_target.x()));
  mission.Command(command);
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
