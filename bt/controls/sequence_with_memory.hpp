#pragma once

#include "bt/core/control_node.hpp"

namespace talon::bt {

/// A Sequence that remembers how far it got.
/// SUCCESS when every child has succeeded; FAILURE when one fails, and the next run resumes
/// at the failed child (earlier children are not ticked again); RUNNING while a child runs,
/// and also after a child that succeeded at once from IDLE when children remain, so a long
/// sequence yields between steps as BehaviorTree.CPP's does. Halting keeps the position.
class SequenceWithMemory : public ControlNode {
 public:
  static constexpr std::string_view kDescription =
      "Ticks children in order and remembers progress: after a FAILURE the next run resumes at "
      "the failed child. Yields RUNNING after each child that succeeds at once. SUCCESS when "
      "all succeed. Halting keeps the position.";

  SequenceWithMemory(std::string name, const NodeConfig& config)
      : ControlNode(std::move(name), config) {}

 private:
  NodeStatus Tick() override;

  int current_child_ = 0;
  int skipped_count_ = 0;
};

}  // namespace talon::bt
