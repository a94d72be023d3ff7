#pragma once

#include <span>
#include <stdexcept>

#include "bt/core/tree_node.hpp"

namespace talon::bt {

/// A node with one or more children that decides which of them to tick.
class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;

  /// Room for the children, from the tree's arena so that loading does not allocate a list
  /// per control node; AddChild fills it in order.
  void ReserveChildren(std::span<TreeNode*> storage) {
    storage_ = storage;
    children_ = storage_.first(0);
  }
  void AddChild(TreeNode& child) {
    if (children_.size() == storage_.size()) {
      throw std::logic_error("ControlNode::AddChild: more children than reserved");
    }
    storage_[children_.size()] = &child;
    children_ = storage_.first(children_.size() + 1);
  }
  std::span<TreeNode* const> children() const { return children_; }
  int child_count() const { return static_cast<int>(children_.size()); }

 protected:
  /// Resets every child to IDLE, halting those still RUNNING, in index order.
  void ResetChildren();
  /// Halts child `index` if RUNNING and resets it to IDLE.
  void HaltChild(int index);
  void HaltChildren() { ResetChildren(); }
  void Halt() override;

  /// The children added so far: the front of storage_.
  std::span<TreeNode*> children_;

 private:
  std::span<TreeNode*> storage_;
};

}  // namespace talon::bt
