#pragma once

#include "bt/core/control_node.hpp"

namespace talon::bt {

/// The loop shared by ReactiveSequence and ReactiveFallback: every child is ticked from the
/// first on every tick. A RUNNING child resets every other child (halting one that ran);
/// the first child to return `kDecisive` (FAILURE for the sequence, SUCCESS for the fallback)
/// ends the run with that status; otherwise the run ends with the other status once every
/// child has returned it.
template <NodeStatus kDecisive>
class ReactiveComposite : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  static constexpr NodeStatus kExhausted =
      kDecisive == NodeStatus::kFailure ? NodeStatus::kSuccess : NodeStatus::kFailure;

  NodeStatus Tick() override {
    bool all_skipped = true;
    if (status() == NodeStatus::kIdle) running_child_ = -1;
    SetStatus(NodeStatus::kRunning);
    const int count = child_count();
    for (int index = 0; index < count; ++index) {
      const NodeStatus child_status = children_[index]->ExecuteTick();
      all_skipped = all_skipped && child_status == NodeStatus::kSkipped;
      if (child_status == NodeStatus::kRunning) {
        for (int other = 0; other < count; ++other) {
          if (other != index) HaltChild(other);
        }
        if (running_child_ == -1) running_child_ = index;
        return NodeStatus::kRunning;
      }
      if (child_status == kDecisive) {
        ResetChildren();
        return kDecisive;
      }
      // Reset a skipped child so that it can be skipped (or run) again next tick.
      if (child_status == NodeStatus::kSkipped) HaltChild(index);
    }
    ResetChildren();
    return all_skipped ? NodeStatus::kSkipped : kExhausted;
  }

  void Halt() override {
    running_child_ = -1;
    ControlNode::Halt();
  }

 private:
  int running_child_ = -1;
};

}  // namespace talon::bt
