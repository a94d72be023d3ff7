#pragma once

#include <vector>

#include "bt/core/tree_node.hpp"

namespace talon::bt {

/// A node with one or more children that decides which of them to tick.
class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;

  void ReserveChildren(int count) { children_.reserve(static_cast<std::size_t>(count)); }
  void AddChild(TreeNode& child) { children_.push_back(&child); }
  const std::vector<TreeNode*>& children() const { return children_; }
  int child_count() const { return static_cast<int>(children_.size()); }

 protected:
  /// Resets every child to IDLE, halting those still RUNNING, in index order.
  void ResetChildren();
  /// Halts child `index` if RUNNING and resets it to IDLE.
  void HaltChild(int index);
  void HaltChildren() { ResetChildren(); }
  void Halt() override;

  std::vector<TreeNode*> children_;
};

}  // namespace talon::bt
