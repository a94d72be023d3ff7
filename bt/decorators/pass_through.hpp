#pragma once

#include "bt/core/decorator_node.hpp"

namespace talon::bt {

/// Stands in for a decorator type with no implementation in `talon check` and `talon dry-run`:
/// it returns its child's result unchanged.
class PassThrough : public DecoratorNode {
 public:
  PassThrough(std::string name, const NodeConfig& config)
      : DecoratorNode(std::move(name), config) {}

 private:
  NodeStatus Tick() override {
    SetStatus(NodeStatus::kRunning);
    const NodeStatus child_status = child_->ExecuteTick();
    if (IsCompleted(child_status)) ResetChild();
    return child_status;
  }
};

}  // namespace talon::bt
