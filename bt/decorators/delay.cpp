#include "bt/decorators/delay.hpp"

namespace talon::bt {

Delay::Delay(std::string name, const NodeConfig& config)
    : DecoratorNode(std::move(name), config), delay_msec_(config, kDelayMsec) {}

NodeStatus Delay::Tick() {
  const double delay_s = delay_msec_.Get() / 1000.0;
  if (!started_) {
    started_ = true;
    started_s_ = now_s();
    SetStatus(NodeStatus::kRunning);
  }
  if (now_s() - started_s_ < delay_s) return NodeStatus::kRunning;
  const NodeStatus child_status = child_->ExecuteTick();
  if (IsCompleted(child_status)) {
    started_ = false;
    ResetChild();
  }
  return child_status;
}

void Delay::Halt() {
  started_ = false;
  DecoratorNode::Halt();
}

}  // namespace talon::bt
