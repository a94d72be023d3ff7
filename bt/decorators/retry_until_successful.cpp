#include "bt/decorators/retry_until_successful.hpp"

namespace talon::bt {

RetryUntilSuccessful::RetryUntilSuccessful(std::string name, const NodeConfig& config)
    : DecoratorNode(std::move(name), config), num_attempts_(config, kNumAttempts) {}

NodeStatus RetryUntilSuccessful::Tick() {
  const int max_attempts = num_attempts_.Get();
  bool more = attempts_ < max_attempts || max_attempts == -1;
  SetStatus(NodeStatus::kRunning);
  while (more) {
    const NodeStatus previous = child_->status();
    const NodeStatus child_status = child_->ExecuteTick();
    switch (child_status) {
      case NodeStatus::kSuccess:
        attempts_ = 0;
        ResetChild();
        return NodeStatus::kSuccess;
      case NodeStatus::kFailure:
        ++attempts_;
        more = attempts_ < max_attempts || max_attempts == -1;
        ResetChild();
        // Yield between attempts so one tick never loops forever on an instant failure.
        if (previous == NodeStatus::kIdle && more) return NodeStatus::kRunning;
        break;
      case NodeStatus::kRunning:
        return NodeStatus::kRunning;
      case NodeStatus::kSkipped:
        ResetChild();
        return NodeStatus::kSkipped;
      case NodeStatus::kIdle:
        throw RuntimeError("child returned IDLE");
    }
  }
  attempts_ = 0;
  return NodeStatus::kFailure;
}

void RetryUntilSuccessful::Halt() {
  attempts_ = 0;
  DecoratorNode::Halt();
}

}  // namespace talon::bt
