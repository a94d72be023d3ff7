#pragma once

#include "bt/controls/reactive_composite.hpp"

namespace talon::bt {

/// Re-ticks every child from the first on each tick, so conditions before a running action
/// are re-checked every tick.
/// SUCCESS when all succeed; FAILURE as soon as one fails (a running later child is halted);
/// RUNNING when a child runs, and every other child is then reset (a RUNNING one halted).
/// Halting resets every child.
class ReactiveSequence : public ReactiveComposite<NodeStatus::kFailure> {
 public:
  static constexpr std::string_view kDescription =
      "Ticks all children from the first on every tick. SUCCESS when all succeed; FAILURE as "
      "soon as one fails, halting the running one; RUNNING when a child runs (the others are "
      "reset). Halting resets all children.";

  ReactiveSequence(std::string name, const NodeConfig& config)
      : ReactiveComposite(std::move(name), config) {}
};

}  // namespace talon::bt
