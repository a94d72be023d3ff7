#pragma once

#include "bt/core/control_node.hpp"

namespace talon::bt {

/// Ticks its children in order until one succeeds.
/// SUCCESS as soon as one succeeds; FAILURE when every child has failed (SKIPPED when every
/// child was skipped); RUNNING while a child runs, resuming at that child next tick.
/// Halting resets every child.
class Fallback : public ControlNode {
 public:
  static constexpr std::string_view kDescription =
      "Ticks children in order until one succeeds. SUCCESS as soon as one succeeds; FAILURE "
      "when all fail; RUNNING while a child runs, resuming at that child. Halting resets all "
      "children.";

  Fallback(std::string name, const NodeConfig& config) : ControlNode(std::move(name), config) {}

 private:
  NodeStatus Tick() override;
  void Halt() override;

  int current_child_ = 0;
  int skipped_count_ = 0;
};

}  // namespace talon::bt
