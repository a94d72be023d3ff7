#pragma once

#include "bt/core/action_node.hpp"

namespace talon::bt {

/// A leaf whose work spans ticks. OnStart runs on the first tick, OnRunning on each later
/// tick while RUNNING; OnHalted when a parent stops it while RUNNING. None may block.
class StatefulActionNode : public ActionNode {
 public:
  using ActionNode::ActionNode;

 protected:
  virtual NodeStatus OnStart() = 0;
  virtual NodeStatus OnRunning() = 0;
  virtual void OnHalted() = 0;

 private:
  NodeStatus Tick() final;
  void Halt() final;
};

}  // namespace talon::bt
