#include "bt/actions/unset_blackboard.hpp"

namespace talon::bt {

UnsetBlackboard::UnsetBlackboard(std::string name, const NodeConfig& config)
    : SyncActionNode(std::move(name), config) {
  const PortBinding& key = detail::FindBinding(config, kKey);
  entry_ = key.entry != nullptr ? key.entry : &config.blackboard->Resolve(key.text);
}

NodeStatus UnsetBlackboard::OnTick() {
  if (entry_->has_value()) entry_->Clear();
  return NodeStatus::kSuccess;
}

}  // namespace talon::bt
