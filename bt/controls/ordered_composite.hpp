#pragma once

#include "bt/core/control_node.hpp"

namespace talon::bt {

/// The loop shared by Sequence and Fallback, which are mirror images: children are ticked in
/// order from where the last tick left off; the first child to return `kDecisive` (FAILURE for
/// a Sequence, SUCCESS for a Fallback) ends the run with that status; when every child has
/// returned the other status the run ends with it (SKIPPED when every child was skipped).
template <NodeStatus kDecisive>
class OrderedComposite : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  static constexpr NodeStatus kExhausted =
      kDecisive == NodeStatus::kFailure ? NodeStatus::kSuccess : NodeStatus::kFailure;

  NodeStatus Tick() override {
    const int count = child_count();
    if (!IsActive(status())) skipped_count_ = 0;
    SetStatus(NodeStatus::kRunning);
    while (current_child_ < count) {
      const NodeStatus child_status = children_[current_child_]->ExecuteTick();
      if (child_status == NodeStatus::kRunning) return NodeStatus::kRunning;
      if (child_status == kDecisive) {
        ResetChildren();
        current_child_ = 0;
        return kDecisive;
      }
      if (child_status == NodeStatus::kSkipped) ++skipped_count_;
      ++current_child_;
    }
    const bool all_skipped = skipped_count_ == count;
    ResetChildren();
    current_child_ = 0;
    skipped_count_ = 0;
    return all_skipped ? NodeStatus::kSkipped : kExhausted;
  }

  void Halt() override {
    current_child_ = 0;
    skipped_count_ = 0;
    ControlNode::Halt();
  }

 private:
  int current_child_ = 0;
  int skipped_count_ = 0;
};

}  // namespace talon::bt
