#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/sync_action_node.hpp"

namespace talon::nodes {

/// Tells the task manager that this UAV has swept the area with that id to the end, so it
/// hands out the next one. Put it after the SearchArea that flew the area. A fault of the tree
/// when the UAV flies alone.
class AreaSearched : public bt::SyncActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Tell the task manager the assigned area has been swept.";
  static bt::PortList Ports();
  AreaSearched(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnTick() override;
  bt::Input<int> area_id_;
};

}  // namespace talon::nodes
