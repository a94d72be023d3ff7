#pragma once

#include "bt/core/decorator_node.hpp"

namespace talon::bt {

/// The root of a SubTree instance, with the instance's own blackboard scope.
/// Returns the subtree's result; RUNNING while it runs. Halting halts the subtree.
class SubTreeNode : public DecoratorNode {
 public:
  static constexpr bool kIsSubTree = true;
  static constexpr std::string_view kDescription =
      "Runs another BehaviorTree with its own blackboard scope (ports remap keys; "
      "_autoremap shares them all). Returns the subtree's result. Halting halts it.";
  SubTreeNode(std::string name, const NodeConfig& config)
      : DecoratorNode(std::move(name), config) {}

 private:
  NodeStatus Tick() override;
};

}  // namespace talon::bt
