#include "nodes/leaves/release_target.hpp"

#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList ReleaseTarget::Ports() {
  return {};
}

ReleaseTarget::ReleaseTarget(std::string name, const bt::NodeConfig& config)
    : SyncActionNode(std::move(name), config) {}

bt::NodeStatus ReleaseTarget::OnTick() {
  if (TeamMember* team = MissionOf(*this).team()) team->Release();
  return bt::NodeStatus::kSuccess;
}

}  // namespace talon::nodes
