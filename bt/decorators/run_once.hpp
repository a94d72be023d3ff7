#pragma once

#include "bt/core/decorator_node.hpp"
#include "bt/core/ports.hpp"

namespace talon::bt {

/// Runs the child to completion once in the tree's life.
/// The child's result the first time (RUNNING while it runs); afterwards SKIPPED when
/// `then_skip` (the default), else the first result again without ticking the child.
/// Halting halts the child; a run that was halted has not happened.
class RunOnce : public DecoratorNode {
 public:
  static constexpr std::string_view kThenSkip = "then_skip";
  static constexpr std::string_view kDescription =
      "Runs the child to completion once; afterwards SKIPPED (then_skip=true) or the first "
      "result again. Halting halts the child.";
  static PortList Ports() {
    return {InputPort<bool>(kThenSkip, "true",
                            "after the first run: skip (true) or repeat the "
                            "first result (false)")};
  }

  RunOnce(std::string name, const NodeConfig& config);

 private:
  NodeStatus Tick() override;

  Input<bool> then_skip_;
  NodeStatus returned_ = NodeStatus::kIdle;
  bool done_ = false;
};

}  // namespace talon::bt
