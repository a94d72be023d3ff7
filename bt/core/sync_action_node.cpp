#include "bt/core/sync_action_node.hpp"

namespace talon::bt {

NodeStatus SyncActionNode::Tick() {
  const NodeStatus status = OnTick();
  if (status == NodeStatus::kRunning || status == NodeStatus::kIdle) {
    throw RuntimeError("a synchronous action returned " + std::string(ToString(status)) +
                       "; it must return SUCCESS or FAILURE (derive from StatefulActionNode "
                       "for work that spans ticks)");
  }
  return status;
}

}  // namespace talon::bt
