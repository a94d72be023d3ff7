#include "bt/core/decorator_node.hpp"

namespace talon::bt {

void DecoratorNode::ResetChild() {
  if (child_ == nullptr) return;
  if (child_->status() == NodeStatus::kRunning) child_->HaltNode();
  child_->ResetStatus();
}

void DecoratorNode::Halt() {
  ResetChild();
  ResetStatus();
}

}  // namespace talon::bt
