#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/sync_action_node.hpp"

namespace talon::nodes {

/// Records that the target is believed popped, so no leaf chases it again.
class MarkPopped : public bt::SyncActionNode {
 public:
  static constexpr std::string_view kDescription = "Mark the target as believed popped.";
  static bt::PortList Ports();
  MarkPopped(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnTick() override;

  bt::Input<int> target_;
};

}  // namespace talon::nodes
