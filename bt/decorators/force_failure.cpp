#include "bt/decorators/force_failure.hpp"

namespace talon::bt {

NodeStatus ForceFailure::Tick() {
  SetStatus(NodeStatus::kRunning);
  const NodeStatus child_status = child_->ExecuteTick();
  if (IsCompleted(child_status)) {
    ResetChild();
    return NodeStatus::kFailure;
  }
  return child_status;
}

}  // namespace talon::bt
