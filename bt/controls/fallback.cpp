#include "bt/controls/fallback.hpp"

namespace talon::bt {

NodeStatus Fallback::Tick() {
  const int count = child_count();
  if (!IsActive(status())) skipped_count_ = 0;
  SetStatus(NodeStatus::kRunning);
  while (current_child_ < count) {
    const NodeStatus child_status = children_[current_child_]->ExecuteTick();
    switch (child_status) {
      case NodeStatus::kRunning:
        return NodeStatus::kRunning;
      case NodeStatus::kSuccess:
        ResetChildren();
        current_child_ = 0;
        return NodeStatus::kSuccess;
      case NodeStatus::kFailure:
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
  return all_skipped ? NodeStatus::kSkipped : NodeStatus::kFailure;
}

void Fallback::Halt() {
  current_child_ = 0;
  skipped_count_ = 0;
  ControlNode::Halt();
}

}  // namespace talon::bt
