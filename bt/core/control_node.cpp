#include "bt/core/control_node.hpp"

namespace talon::bt {

void ControlNode::ResetChildren() {
  for (TreeNode* child : children_) {
    if (child->status() == NodeStatus::kRunning) child->HaltNode();
    child->ResetStatus();
  }
}

void ControlNode::HaltChild(int index) {
  TreeNode* child = children_[static_cast<std::size_t>(index)];
  if (child->status() == NodeStatus::kRunning) child->HaltNode();
  child->ResetStatus();
}

void ControlNode::Halt() {
  ResetChildren();
  ResetStatus();
}

}  // namespace talon::bt
