#include "bt/controls/reactive_fallback.hpp"

namespace talon::bt {

NodeStatus ReactiveFallback::Tick() {
  bool all_skipped = true;
  if (status() == NodeStatus::kIdle) running_child_ = -1;
  SetStatus(NodeStatus::kRunning);
  const int count = child_count();
  for (int index = 0; index < count; ++index) {
    const NodeStatus child_status = children_[index]->ExecuteTick();
    all_skipped = all_skipped && child_status == NodeStatus::kSkipped;
    switch (child_status) {
      case NodeStatus::kRunning:
        for (int other = 0; other < count; ++other) {
          if (other != index) HaltChild(other);
        }
        if (running_child_ == -1) running_child_ = index;
        return NodeStatus::kRunning;
      case NodeStatus::kFailure:
        break;
      case NodeStatus::kSuccess:
        ResetChildren();
        return NodeStatus::kSuccess;
      case NodeStatus::kSkipped:
        HaltChild(index);
        break;
      case NodeStatus::kIdle:
        throw RuntimeError("child returned IDLE");
    }
  }
  ResetChildren();
  return all_skipped ? NodeStatus::kSkipped : NodeStatus::kFailure;
}

void ReactiveFallback::Halt() {
  running_child_ = -1;
  ControlNode::Halt();
}

}  // namespace talon::bt
