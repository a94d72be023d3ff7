#include "bt/decorators/force_success.hpp"

namespace talon::bt {

NodeStatus ForceSuccess::Tick() {
  SetStatus(NodeStatus::kRunning);
  const NodeStatus child_status = child_->ExecuteTick();
  if (IsCompleted(child_status)) {
    ResetChild();
    return NodeStatus::kSuccess;
  }
  return child_status;
}

}  // namespace talon::bt
