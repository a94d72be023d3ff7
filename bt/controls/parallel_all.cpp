#include "bt/controls/parallel_all.hpp"

#include <stdexcept>

namespace talon::bt {

ParallelAll::ParallelAll(std::string name, const NodeConfig& config)
    : ControlNode(std::move(name), config), max_failures_port_(config, kMaxFailures) {}

int ParallelAll::Threshold(int max_failures) const {
  return max_failures < 0 ? child_count() + max_failures + 1 : max_failures;
}

void ParallelAll::Validate() const {
  if (max_failures_port_.entry() != nullptr) return;
  const auto max_failures = max_failures_port_.TryGet();
  if (max_failures && Threshold(*max_failures) > child_count()) {
    throw std::invalid_argument("max_failures " + std::to_string(*max_failures) + " exceeds the " +
                                std::to_string(child_count()) + " children; it can never fail");
  }
}

NodeStatus ParallelAll::Tick() {
  const int count = child_count();
  const int failure_threshold = Threshold(max_failures_port_.Get());
  if (failure_threshold > count) {
    throw RuntimeError("max_failures exceeds the number of children");
  }
  if (completed_.size() != children_.size()) {
    completed_.assign(children_.size(), 0);
    completed_count_ = 0;
  }
  SetStatus(NodeStatus::kRunning);
  int skipped_count = 0;
  for (int index = 0; index < count; ++index) {
    if (completed_[index]) continue;
    const NodeStatus child_status = children_[index]->ExecuteTick();
    switch (child_status) {
      case NodeStatus::kSuccess:
        completed_[index] = 1;
        ++completed_count_;
        break;
      case NodeStatus::kFailure:
        completed_[index] = 1;
        ++completed_count_;
        ++failure_count_;
        break;
      case NodeStatus::kRunning:
        break;
      case NodeStatus::kSkipped:
        ++skipped_count;
        break;
      case NodeStatus::kIdle:
        throw RuntimeError("child returned IDLE");
    }
  }
  if (skipped_count == count) return NodeStatus::kSkipped;
  if (skipped_count + completed_count_ >= count) {
    HaltChildren();
    completed_.assign(children_.size(), 0);
    completed_count_ = 0;
    const NodeStatus result =
        failure_count_ >= failure_threshold ? NodeStatus::kFailure : NodeStatus::kSuccess;
    failure_count_ = 0;
    return result;
  }
  return NodeStatus::kRunning;
}

void ParallelAll::Halt() {
  completed_.assign(children_.size(), 0);
  completed_count_ = 0;
  failure_count_ = 0;
  ControlNode::Halt();
}

}  // namespace talon::bt
