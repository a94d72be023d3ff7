#include "bt/controls/if_then_else.hpp"

namespace talon::bt {

NodeStatus IfThenElse::Tick() {
  SetStatus(NodeStatus::kRunning);
  if (branch_ == 0) {
    const NodeStatus condition = children_[0]->ExecuteTick();
    if (condition == NodeStatus::kRunning) return NodeStatus::kRunning;
    if (condition == NodeStatus::kSuccess) {
      branch_ = 1;
    } else if (condition == NodeStatus::kFailure) {
      if (child_count() == 3) {
        branch_ = 2;
      } else {
        return NodeStatus::kFailure;
      }
    } else {
      return condition;
    }
  }
  const NodeStatus result = children_[branch_]->ExecuteTick();
  if (result == NodeStatus::kRunning) return NodeStatus::kRunning;
  ResetChildren();
  branch_ = 0;
  return result;
}

void IfThenElse::Halt() {
  branch_ = 0;
  ControlNode::Halt();
}

}  // namespace talon::bt
