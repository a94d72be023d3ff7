#pragma once

#include "bt/core/decorator_node.hpp"

namespace talon::bt {

/// Restarts the child each time it succeeds. RUNNING while the child runs or succeeds;
/// FAILURE when it fails. Halting halts the child.
class KeepRunningUntilFailure : public DecoratorNode {
 public:
  static constexpr std::string_view kDescription =
      "Restarts the child whenever it succeeds: RUNNING until the child fails, then FAILURE. "
      "Halting halts the child.";
  KeepRunningUntilFailure(std::string name, const NodeConfig& config)
      : DecoratorNode(std::move(name), config) {}

 private:
  NodeStatus Tick() override;
};

}  // namespace talon::bt
