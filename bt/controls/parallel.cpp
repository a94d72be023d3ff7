#include "bt/controls/parallel.hpp"

#include <stdexcept>

namespace talon::bt {

Parallel::Parallel(std::string name, const NodeConfig& config)
    : ControlNode(std::move(name), config),
      success_count_port_(config, kSuccessCount),
      failure_count_port_(config, kFailureCount) {}

int Parallel::Threshold(int count) const {
  return count < 0 ? child_count() + count + 1 : count;
}

void Parallel::Validate() const {
  // Only literal thresholds can be checked before the first tick.
  auto check = [this](const Input<int>& port, std::string_view what) {
    if (port.entry() != nullptr) return;
    const std::optional<int> setting = port.TryGet();
    if (!setting) return;
    const int needed = Threshold(*setting);
    if (needed < 0 || needed > child_count()) {
      throw std::invalid_argument(std::string(what) + " " + std::to_string(*setting) + " needs " +
                                  std::to_string(needed) + " children but there are " +
                                  std::to_string(child_count()));
    }
  };
  check(success_count_port_, kSuccessCount);
  check(failure_count_port_, kFailureCount);
}

void Parallel::Clear() {
  completed_.assign(children_.size(), 0);
  success_count_ = 0;
  failure_count_ = 0;
}

NodeStatus Parallel::Tick() {
  const int count = child_count();
  const int success_setting = success_count_port_.Get();
  const int required_success = Threshold(success_setting);
  const int required_failure = Threshold(failure_count_port_.Get());
  if (required_success > count || required_failure > count) {
    throw RuntimeError("thresholds need more children than the " + std::to_string(count) +
                       " there are");
  }
  if (completed_.size() != children_.size()) Clear();
  SetStatus(NodeStatus::kRunning);
  int skipped_count = 0;
  for (int index = 0; index < count; ++index) {
    if (!completed_[index]) {
      const NodeStatus child_status = children_[index]->ExecuteTick();
      switch (child_status) {
        case NodeStatus::kSkipped:
          ++skipped_count;
          break;
        case NodeStatus::kSuccess:
          completed_[index] = 1;
          ++success_count_;
          break;
        case NodeStatus::kFailure:
          completed_[index] = 1;
          ++failure_count_;
          break;
        case NodeStatus::kRunning:
          break;
        case NodeStatus::kIdle:
          throw RuntimeError("child returned IDLE");
      }
    }
    if (success_count_ >= required_success ||
        (success_setting < 0 && success_count_ + skipped_count >= required_success)) {
      Clear();
      ResetChildren();
      return NodeStatus::kSuccess;
    }
    if (count - failure_count_ < required_success || failure_count_ == required_failure) {
      Clear();
      ResetChildren();
      return NodeStatus::kFailure;
    }
  }
  return skipped_count == count ? NodeStatus::kSkipped : NodeStatus::kRunning;
}

void Parallel::Halt() {
  Clear();
  ControlNode::Halt();
}

}  // namespace talon::bt
