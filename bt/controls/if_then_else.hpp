#pragma once

#include "bt/core/control_node.hpp"

namespace talon::bt {

/// Two or three children: a condition, a "then" and an optional "else".
/// The condition is ticked once per run; then the chosen branch runs to completion and its
/// result is returned (RUNNING while it runs; the condition is not re-evaluated). With two
/// children a failed condition gives FAILURE. Halting resets every child.
class IfThenElse : public ControlNode {
 public:
  static constexpr int kMinChildren = 2;
  static constexpr int kMaxChildren = 3;
  static constexpr std::string_view kDescription =
      "Children: condition, then, optional else. Ticks the condition once per run, then runs "
      "the chosen branch to completion and returns its result; with no else a failed condition "
      "is FAILURE. Halting resets all children.";

  IfThenElse(std::string name, const NodeConfig& config) : ControlNode(std::move(name), config) {}

 private:
  NodeStatus Tick() override;
  void Halt() override;

  int branch_ = 0;
};

}  // namespace talon::bt
