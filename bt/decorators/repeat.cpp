#include "bt/decorators/repeat.hpp"

namespace talon::bt {

Repeat::Repeat(std::string name, const NodeConfig& config)
    : DecoratorNode(std::move(name), config), num_cycles_(config, kNumCycles) {}

NodeStatus Repeat::Tick() {
  const int max_cycles = num_cycles_.Get();
  bool more = cycles_ < max_cycles || max_cycles == -1;
  SetStatus(NodeStatus::kRunning);
  while (more) {
    const NodeStatus previous = child_->status();
    const NodeStatus child_status = child_->ExecuteTick();
    switch (child_status) {
      case NodeStatus::kSuccess:
        ++cycles_;
        more = cycles_ < max_cycles || max_cycles == -1;
        ResetChild();
        if (previous == NodeStatus::kIdle && more) return NodeStatus::kRunning;
        break;
      case NodeStatus::kFailure:
        cycles_ = 0;
        ResetChild();
        return NodeStatus::kFailure;
      case NodeStatus::kRunning:
        return NodeStatus::kRunning;
      case NodeStatus::kSkipped:
        ResetChild();
        return NodeStatus::kSkipped;
      case NodeStatus::kIdle:
        throw RuntimeError("child returned IDLE");
    }
  }
  cycles_ = 0;
  return NodeStatus::kSuccess;
}

void Repeat::Halt() {
  cycles_ = 0;
  DecoratorNode::Halt();
}

}  // namespace talon::bt
