#pragma once

#include "bt/core/sync_action_node.hpp"

namespace talon::bt {

/// FAILURE, every tick.
class AlwaysFailure : public SyncActionNode {
 public:
  static constexpr std::string_view kDescription = "Returns FAILURE.";
  AlwaysFailure(std::string name, const NodeConfig& config)
      : SyncActionNode(std::move(name), config) {}

 private:
  NodeStatus OnTick() override { return NodeStatus::kFailure; }
};

}  // namespace talon::bt
