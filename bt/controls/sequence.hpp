#pragma once

#include "bt/controls/ordered_composite.hpp"

namespace talon::bt {

/// Ticks its children in order while they succeed.
/// SUCCESS when every child has succeeded (SKIPPED when every child was skipped); FAILURE
/// as soon as one fails, and the next run starts again at the first child; RUNNING while a
/// child runs, and the next tick resumes at that child without re-ticking earlier ones.
/// Halting resets every child and starts the next run from the first.
class Sequence : public OrderedComposite<NodeStatus::kFailure> {
 public:
  static constexpr std::string_view kDescription =
      "Ticks children in order while they succeed. SUCCESS when all succeed; FAILURE as soon "
      "as one fails (restarting from the first child); RUNNING while a child runs, resuming at "
      "that child. Halting resets all children.";

  Sequence(std::string name, const NodeConfig& config)
      : OrderedComposite(std::move(name), config) {}
};

}  // namespace talon::bt
