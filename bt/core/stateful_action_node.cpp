#include "bt/core/stateful_action_node.hpp"

namespace talon::bt {

NodeStatus StatefulActionNode::Tick() {
  const NodeStatus previous = status();
  if (previous == NodeStatus::kIdle) {
    const NodeStatus started = OnStart();
    if (started == NodeStatus::kIdle) throw RuntimeError("OnStart() returned IDLE");
    return started;
  }
  if (previous == NodeStatus::kRunning) {
    const NodeStatus running = OnRunning();
    if (running == NodeStatus::kIdle) throw RuntimeError("OnRunning() returned IDLE");
    return running;
  }
  return previous;
}

void StatefulActionNode::Halt() {
  if (status() == NodeStatus::kRunning) OnHalted();
  ResetStatus();
}

}  // namespace talon::bt
