#include "nodes/leaves/balloons_remaining.hpp"

#include <algorithm>

#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList BalloonsRemaining::Ports() {
  return {};
}

BalloonsRemaining::BalloonsRemaining(std::string name, const bt::NodeConfig& config)
    : ConditionNode(std::move(name), config) {}

bool BalloonsRemaining::Check() {
  const MissionContext& mission = MissionOf(*this);
  const auto& balloons = mission.world_model().balloons();
  const auto popped = std::count_if(balloons.begin(), balloons.end(),
                                    [](const BelievedBalloon& belief) { return belief.popped; });
  return popped < mission.setup().balloons_expected;
}

}  // namespace talon::nodes
