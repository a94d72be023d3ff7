#include "nodes/leaves/area_searched.hpp"

#include "bt/core/errors.hpp"
#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList AreaSearched::Ports() {
  return {bt::InputPort<int>("area_id", "the id AssignedArea wrote")};
}

AreaSearched::AreaSearched(std::string name, const bt::NodeConfig& config)
    : SyncActionNode(std::move(name), config), area_id_(config, "area_id") {}

bt::NodeStatus AreaSearched::OnTick() {
  TeamMember* team = MissionOf(*this).team();
  if (team == nullptr) {
    throw bt::RuntimeError("this UAV flies alone: there is no task manager to tell");
  }
  team->MarkAreaSwept(area_id_.Get());
  return bt::NodeStatus::kSuccess;
}

}  // namespace talon::nodes
