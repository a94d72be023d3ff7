#pragma once

#include "bt/core/tree_node.hpp"

namespace talon::bt {

/// A leaf that answers a question without side effects: Check true is SUCCESS, false is
/// FAILURE. It is never RUNNING, so halting it only resets it.
class ConditionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;

 protected:
  virtual bool Check() = 0;

 private:
  NodeStatus Tick() final { return Check() ? NodeStatus::kSuccess : NodeStatus::kFailure; }
};

}  // namespace talon::bt
