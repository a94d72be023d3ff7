#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/sync_action_node.hpp"

namespace talon::nodes {

/// Gives up this UAV's claim, so another may chase the balloon (after the attempts failed).
/// SUCCESS, also when there is nothing to release.
class ReleaseTarget : public bt::SyncActionNode {
 public:
  static constexpr std::string_view kDescription =
      "Give up the claim on the target so another UAV may take it.";
  static bt::PortList Ports();
  ReleaseTarget(std::string name, const bt::NodeConfig& config);

 private:
  bt::NodeStatus OnTick() override;
};

}  // namespace talon::nodes
