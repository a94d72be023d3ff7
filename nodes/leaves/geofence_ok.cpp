#include "nodes/leaves/geofence_ok.hpp"

#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList GeofenceOK::Ports() {
  return {};
}

GeofenceOK::GeofenceOK(std::string name, const bt::NodeConfig& config)
    : ConditionNode(std::move(name), config) {}

bool GeofenceOK::Check() {
  const MissionContext& mission = MissionOf(*this);
  return mission.geofence().Contains(mission.pose().p_WB);
}

}  // namespace talon::nodes
