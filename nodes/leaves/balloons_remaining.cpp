#include "nodes/leaves/balloons_remaining.hpp"

#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList BalloonsRemaining::Ports() {
  return {};
}

BalloonsRemaining::BalloonsRemaining(std::string name, const bt::NodeConfig& config)
    : ConditionNode(std::move(name), config) {}

bool BalloonsRemaining::Check() {
  const MissionContext& mission = MissionOf(*this);
  return mission.world_model().PoppedCount() < mission.setup().balloons_expected;
}

}  // namespace talon::nodes
