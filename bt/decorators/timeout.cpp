#include "bt/decorators/timeout.hpp"

namespace talon::bt {

Timeout::Timeout(std::string name, const NodeConfig& config)
    : DecoratorNode(std::move(name), config), msec_(config, kMsec) {}

NodeStatus Timeout::Tick() {
  const double timeout_s = msec_.Get() / 1000.0;
  if (!started_) {
    started_ = true;
    started_s_ = now_s();
    SetStatus(NodeStatus::kRunning);
  }
  // BehaviorTree.CPP halts the child from a timer thread; on the mission clock the deadline is
  // noticed at the first tick at or after it.
  if (timeout_s > 0.0 && now_s() - started_s_ >= timeout_s) {
    started_ = false;
    ResetChild();
    // Short fixed text: a firing timeout must not allocate on the tick path.
    SetFailureReason("timed out");
    return NodeStatus::kFailure;
  }
  const NodeStatus child_status = child_->ExecuteTick();
  if (IsCompleted(child_status)) {
    started_ = false;
    ResetChild();
  }
  return child_status;
}

void Timeout::Halt() {
  started_ = false;
  DecoratorNode::Halt();
}

}  // namespace talon::bt
