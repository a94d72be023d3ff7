#include "bt/controls/sequence.hpp"

namespace talon::bt {

NodeStatus Sequence::Tick() {
  const int count = child_count();
  if (!IsActive(status())) skipped_count_ = 0;
  SetStatus(NodeStatus::kRunning);
  while (current_child_ < count) {
    const NodeStatus child_status = children_[current_child_]->ExecuteTick();
    switch (child_status) {
      case NodeStatus::kRunning:
        return NodeStatus::kRunning;
      case NodeStatus::kFailure:
        ResetChildren();
        current_child_ = 0;
        return NodeStatus::kFailure;
      case NodeStatus::kSuccess:
        ++current_child_;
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
  skipped_count_ = 0;
  return all_skipped ? NodeStatus::kSkipped : NodeStatus::kSuccess;
}

void Sequence::Halt() {
  current_child_ = 0;
  skipped_count_ = 0;
  ControlNode::Halt();
}

}  // namespace talon::bt
