#include "bt/decorators/run_once.hpp"

namespace talon::bt {

RunOnce::RunOnce(std::string name, const NodeConfig& config)
    : DecoratorNode(std::move(name), config), then_skip_(config, kThenSkip) {}

NodeStatus RunOnce::Tick() {
  if (done_) return then_skip_.Get() ? NodeStatus::kSkipped : returned_;
  SetStatus(NodeStatus::kRunning);
  const NodeStatus child_status = child_->ExecuteTick();
  if (IsCompleted(child_status)) {
    done_ = true;
    returned_ = child_status;
    ResetChild();
  }
  return child_status;
}

}  // namespace talon::bt
