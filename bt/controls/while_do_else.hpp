#pragma once

#include "bt/core/control_node.hpp"

namespace talon::bt {

/// Two or three children: a condition, a "do" and an optional "else". Unlike IfThenElse the
/// condition is re-evaluated on every tick: when it changes, the branch that was running is
/// halted. Returns the running branch's result (FAILURE for a failed condition without an
/// else). Halting resets every child.
class WhileDoElse : public ControlNode {
 public:
  static constexpr int kMinChildren = 2;
  static constexpr int kMaxChildren = 3;
  static constexpr std::string_view kDescription =
      "Children: condition, do, optional else. Re-evaluates the condition every tick and runs "
      "the matching branch, halting the other; returns that branch's result (FAILURE for a "
      "false condition with no else). Halting resets all children.";

  WhileDoElse(std::string name, const NodeConfig& config) : ControlNode(std::move(name), config) {}

 private:
  NodeStatus Tick() override;
};

}  // namespace talon::bt
