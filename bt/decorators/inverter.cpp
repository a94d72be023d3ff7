#include "bt/decorators/inverter.hpp"

namespace talon::bt {

NodeStatus Inverter::Tick() {
  SetStatus(NodeStatus::kRunning);
  const NodeStatus child_status = child_->ExecuteTick();
  switch (child_status) {
    case NodeStatus::kSuccess:
      ResetChild();
      return NodeStatus::kFailure;
    case NodeStatus::kFailure:
      ResetChild();
      return NodeStatus::kSuccess;
    case NodeStatus::kRunning:
    case NodeStatus::kSkipped:
      return child_status;
    case NodeStatus::kIdle:
      break;
  }
  throw RuntimeError("child returned IDLE");
}

}  // namespace talon::bt
