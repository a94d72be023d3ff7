#pragma once

#include "bt/controls/ordered_composite.hpp"

namespace talon::bt {

/// Ticks its children in order until one succeeds.
/// SUCCESS as soon as one succeeds; FAILURE when every child has failed (SKIPPED when every
/// child was skipped); RUNNING while a child runs, resuming at that child next tick.
/// Halting resets every child.
class Fallback : public OrderedComposite<NodeStatus::kSuccess> {
 public:
  static constexpr std::string_view kDescription =
      "Ticks children in order until one succeeds. SUCCESS as soon as one succeeds; FAILURE "
      "when all fail; RUNNING while a child runs, resuming at that child. Halting resets all "
      "children.";

  Fallback(std::string name, const NodeConfig& config)
      : OrderedComposite(std::move(name), config) {}
};

}  // namespace talon::bt
