#pragma once

#include "bt/core/control_node.hpp"

namespace talon::bt {

/// Re-ticks every child from the first on each tick, so conditions before a running action
/// are re-checked every tick.
/// SUCCESS when all succeed; FAILURE as soon as one fails (a running later child is halted);
/// RUNNING when a child runs, and every other child is then reset (a RUNNING one halted).
/// Halting resets every child.
class ReactiveSequence : public ControlNode {
 public:
  static constexpr std::string_view kDescription =
      "Ticks all children from the first on every tick. SUCCESS when all succeed; FAILURE as "
      "soon as one fails, halting the running one; RUNNING when a child runs (the others are "
      "reset). Halting resets all children.";

  ReactiveSequence(std::string name, const NodeConfig& config)
      : ControlNode(std::move(name), config) {}

 private:
  NodeStatus Tick() override;
  void Halt() override;

  int running_child_ = -1;
};

}  // namespace talon::bt
