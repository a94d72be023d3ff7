#include "nodes/leaves/select_target.hpp"

#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList SelectTarget::Ports() {
  return {bt::OutputPort<int>("target", "the balloon chosen (its world-model id)"),
          bt::InputPort<int>("min_consecutive", "3", "frames a balloon must be seen in a row"),
          bt::InputPort<int>("max_attempts", "6", "balloons approached this often are ignored")};
}

SelectTarget::SelectTarget(std::string name, const bt::NodeConfig& config)
    : SyncActionNode(std::move(name), config),
      target_(config, "target"),
      min_consecutive_(config, "min_consecutive"),
      max_attempts_(config, "max_attempts") {}

bt::NodeStatus SelectTarget::OnTick() {
  MissionContext& mission = MissionOf(*this);
  const std::optional<int> nearest =
      mission.EngageableInView(min_consecutive_.Get(), max_attempts_.Get());
  if (!nearest) {
    SetFailureReason("no balloon worth engaging in view");
    return bt::NodeStatus::kFailure;
  }
  target_.Set(*nearest);
  mission.SetCurrentTarget(*nearest);
  return bt::NodeStatus::kSuccess;
}

}  // namespace talon::nodes
