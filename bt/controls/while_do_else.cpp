#include "bt/controls/while_do_else.hpp"

namespace talon::bt {

NodeStatus WhileDoElse::Tick() {
  SetStatus(NodeStatus::kRunning);
  const NodeStatus condition = children_[0]->ExecuteTick();
  if (condition == NodeStatus::kRunning) return NodeStatus::kRunning;
  NodeStatus result = NodeStatus::kIdle;
  if (condition == NodeStatus::kSuccess) {
    if (child_count() == 3) HaltChild(2);
    result = children_[1]->ExecuteTick();
  } else if (condition == NodeStatus::kFailure) {
    if (child_count() == 3) {
      HaltChild(1);
      result = children_[2]->ExecuteTick();
    } else {
      result = NodeStatus::kFailure;
    }
  } else {
    return condition;
  }
  if (result == NodeStatus::kRunning) return NodeStatus::kRunning;
  ResetChildren();
  return result;
}

}  // namespace talon::bt
