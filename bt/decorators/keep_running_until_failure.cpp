#include "bt/decorators/keep_running_until_failure.hpp"

namespace talon::bt {

NodeStatus KeepRunningUntilFailure::Tick() {
  SetStatus(NodeStatus::kRunning);
  const NodeStatus child_status = child_->ExecuteTick();
  switch (child_status) {
    case NodeStatus::kFailure:
      ResetChild();
      return NodeStatus::kFailure;
    case NodeStatus::kSuccess:
      ResetChild();
      return NodeStatus::kRunning;
    case NodeStatus::kRunning:
      return NodeStatus::kRunning;
    case NodeStatus::kSkipped:
      // BehaviorTree.CPP returns its own status here, which it has just set to RUNNING.
      return NodeStatus::kRunning;
    case NodeStatus::kIdle:
      break;
  }
  throw RuntimeError("child returned IDLE");
}

}  // namespace talon::bt
