#include "bt/actions/sleep.hpp"

namespace talon::bt {

Sleep::Sleep(std::string name, const NodeConfig& config)
    : StatefulActionNode(std::move(name), config), msec_(config, kMsec) {}

NodeStatus Sleep::OnStart() {
  const double duration_s = msec_.Get() / 1000.0;
  if (duration_s <= 0.0) return NodeStatus::kSuccess;
  wake_s_ = now_s() + duration_s;
  return NodeStatus::kRunning;
}

NodeStatus Sleep::OnRunning() {
  return now_s() >= wake_s_ ? NodeStatus::kSuccess : NodeStatus::kRunning;
}

}  // namespace talon::bt
