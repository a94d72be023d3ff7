#include "bt/controls/sequence_with_memory.hpp"

namespace talon::bt {

NodeStatus SequenceWithMemory::Tick() {
  const int count = child_count();
  if (!IsActive(status())) skipped_count_ = 0;
  SetStatus(NodeStatus::kRunning);
  while (current_child_ < count) {
    TreeNode* child = children_[current_child_];
    const NodeStatus previous = child->status();
    const NodeStatus child_status = child->ExecuteTick();
    switch (child_status) {
      case NodeStatus::kRunning:
        return NodeStatus::kRunning;
      case NodeStatus::kFailure:
        for (int index = current_child_; index < count; ++index)
          HaltChild(index);
        return NodeStatus::kFailure;
      case NodeStatus::kSuccess:
        ++current_child_;
        // BehaviorTree.CPP yields here so a wake-up signal can interrupt the sequence.
        if (previous == NodeStatus::kIdle && current_child_ < count) {
          return NodeStatus::kRunning;
        }
        break;
      case NodeStatus::kSkipped:
        ++current_child_;
        ++skipped_count_;
        break;
      case NodeStatus::kIdle:
        throw RuntimeError("child returned IDLE");
    }
  }
  const bool all_skipped = skipped_count_ == count;
  ResetChildren();
  current_child_ = 0;
  return all_skipped ? NodeStatus::kSkipped : NodeStatus::kSuccess;
}

}  // namespace talon::bt
