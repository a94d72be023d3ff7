#pragma once

#include "bt/controls/reactive_composite.hpp"

namespace talon::bt {

/// Re-ticks every child from the first on each tick until one succeeds, so a higher-priority
/// child that starts succeeding pre-empts a lower one that runs.
/// SUCCESS as soon as one succeeds (a running later child is halted); FAILURE when all fail;
/// RUNNING when a child runs (every other child is reset). Halting resets every child.
class ReactiveFallback : public ReactiveComposite<NodeStatus::kSuccess> {
 public:
  static constexpr std::string_view kDescription =
      "Ticks all children from the first on every tick until one succeeds. SUCCESS as soon as "
      "one succeeds, halting the running one; FAILURE when all fail; RUNNING when a child "
      "runs. Halting resets all children.";

  ReactiveFallback(std::string name, const NodeConfig& config)
      : ReactiveComposite(std::move(name), config) {}
};

}  // namespace talon::bt
