#include "bt/decorators/subtree_node.hpp"

namespace talon::bt {

NodeStatus SubTreeNode::Tick() {
  if (status() == NodeStatus::kIdle) SetStatus(NodeStatus::kRunning);
  const NodeStatus child_status = child_->ExecuteTick();
  if (IsCompleted(child_status)) ResetChild();
  return child_status;
}

}  // namespace talon::bt
