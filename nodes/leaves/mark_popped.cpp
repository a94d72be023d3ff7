#include "nodes/leaves/mark_popped.hpp"

#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList MarkPopped::Ports() {
  return {bt::InputPort<int>("target", "the balloon to mark as popped")};
}

MarkPopped::MarkPopped(std::string name, const bt::NodeConfig& config)
    : SyncActionNode(std::move(name), config), target_(config, "target") {}

bt::NodeStatus MarkPopped::OnTick() {
  MissionContext& mission = MissionOf(*this);
  BelievedBalloon& target = TargetOf(mission, target_.Get());
  target.popped = true;
  // Its remains, or the background where it stood, may have refuted its last track (the
  // depth camera sees further there now): it was a balloon, and its pole still stands.
  target.refuted = false;
  mission.SetCurrentTarget(std::nullopt);
  return bt::NodeStatus::kSuccess;
}

}  // namespace talon::nodes
