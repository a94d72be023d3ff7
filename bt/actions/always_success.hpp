#pragma once

#include "bt/core/sync_action_node.hpp"

namespace talon::bt {

/// SUCCESS, every tick.
class AlwaysSuccess : public SyncActionNode {
 public:
  static constexpr std::string_view kDescription = "Returns SUCCESS.";
  AlwaysSuccess(std::string name, const NodeConfig& config)
      : SyncActionNode(std::move(name), config) {}

 private:
  NodeStatus OnTick() override { return NodeStatus::kSuccess; }
};

}  // namespace talon::bt
