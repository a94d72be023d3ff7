#include "nodes/leaves/time_remaining.hpp"

#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList TimeRemaining::Ports() {
  return {bt::InputPort<double>("min_remaining_s", "30", "mission time that must remain")
              .NonNegative()};
}

TimeRemaining::TimeRemaining(std::string name, const bt::NodeConfig& config)
    : ConditionNode(std::move(name), config), min_remaining_s_(config, "min_remaining_s") {}

bool TimeRemaining::Check() {
  const MissionContext& mission = MissionOf(*this);
  return mission.setup().time_limit_s - now_s() >= min_remaining_s_.Get();
}

}  // namespace talon::nodes
