#pragma once

#include "bt/core/condition_node.hpp"
#include "bt/core/ports.hpp"

namespace talon::nodes {

/// SUCCESS while the estimated position is inside the geofence (the arena less its margin).
/// The mission loop filters every command through the fence anyway; this lets a tree react.
class GeofenceOK : public bt::ConditionNode {
 public:
  static constexpr std::string_view kDescription = "The vehicle is inside the geofence.";
  static bt::PortList Ports();
  GeofenceOK(std::string name, const bt::NodeConfig& config);

 private:
  bool Check() override;
};

}  // namespace talon::nodes
