#pragma once

#include "bt/core/tree_node.hpp"

namespace talon::bt {

/// A node with exactly one child whose result it transforms.
class DecoratorNode : public TreeNode {
 public:
  using TreeNode::TreeNode;

  void SetChild(TreeNode& child) {
    child_ = &child;
    ResetChildAfterTick(child_);
  }
  TreeNode* child() const { return child_; }
  /// The child slot itself, so ChildrenOf can present it as a one-element list.
  TreeNode* const& child_ref() const { return child_; }

 protected:
  /// Halts the child if RUNNING and resets it to IDLE.
  void ResetChild();
  void Halt() override;

  TreeNode* child_ = nullptr;
};

}  // namespace talon::bt
