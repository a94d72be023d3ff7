#include "nodes/leaves/revisit.hpp"

#include <algorithm>
#include <stdexcept>

#include "bt/core/errors.hpp"
#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList Revisit::Ports() {
  return {
      bt::InputPort<int>("target", "the balloon whose spot to look at again"),
      bt::InputPort<double>("standoff_m", "4.0", "viewing distance").Positive(),
      bt::InputPort<double>("speed_m_s", "2.0", "cruise speed").Positive(),
      bt::InputPort<double>("height_above_m", "0.5",
                            "look from this much above the balloon, clear of its pole"),
      bt::InputPort<double>("timeout_s", "25", "fail if not at the viewpoint by then").Positive()};
}

Revisit::Revisit(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      target_(config, "target"),
      standoff_m_(config, "standoff_m"),
      speed_m_s_(config, "speed_m_s"),
      height_above_m_(config, "height_above_m"),
      timeout_s_(config, "timeout_s") {}

bt::NodeStatus Revisit::OnStart() {
  MissionContext& mission = MissionOf(*this);
  const BelievedBalloon& target = TargetOf(mission, target_.Get());
  control::RevisitPlanner::Params params;
  params.standoff_m = standoff_m_.Get();
  params.speed_max_m_s = speed_m_s_.Get();
  params.pole_clearance_m = mission.pole_clearance_m();
  params.altitude_m =
      std::clamp(target.p_W.z() + height_above_m_.Get(), 1.0, mission.geofence().params().z_max_m);
  try {
    planner_.emplace(params);
  } catch (const std::invalid_argument& error) {
    throw bt::RuntimeError(error.what());
  }
  const auto viewpoint = planner_->ComputeViewpoint(target.p_W, mission.pose().p_WB,
                                                    &mission.geofence(), mission.known_poles());
  if (!viewpoint) {
    SetFailureReason("no viewpoint at the stand-off lies inside the geofence");
    return bt::NodeStatus::kFailure;
  }
  viewpoint_ = *viewpoint;
  mission.SetCurrentTarget(target.id);
  give_up_s_ = now_s() + timeout_s_.Get();
  return OnRunning();
}

bt::NodeStatus Revisit::OnRunning() {
  MissionContext& mission = MissionOf(*this);
  const control::RevisitPlanner::Output out = planner_->Command(mission.state(), viewpoint_);
  if (out.arrived) return bt::NodeStatus::kSuccess;
  if (now_s() >= give_up_s_) {
    SetFailureReason("not at the viewpoint by the timeout");
    return bt::NodeStatus::kFailure;
  }
  mission.Command(out.command);
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
