#pragma once

#include "bt/core/action_node.hpp"

namespace talon::bt {

/// A leaf that finishes within its tick: OnTick returns SUCCESS or FAILURE. Returning
/// RUNNING is a fault: the tree stops with FAILURE and names the node.
class SyncActionNode : public ActionNode {
 public:
  using ActionNode::ActionNode;

 protected:
  virtual NodeStatus OnTick() = 0;

 private:
  NodeStatus Tick() final;
};

}  // namespace talon::bt
