#pragma once

#include "bt/core/decorator_node.hpp"
#include "bt/core/ports.hpp"
#include "bt/script/script.hpp"

namespace talon::bt {

/// Ticks the child only when the `if` script holds; otherwise returns `else`.
/// Once the child has started, it is ticked until it finishes without re-checking `if`;
/// BehaviorTree.CPP keeps that "started" mark even across a halt, and so does this node.
/// Halting halts the child.
class Precondition : public DecoratorNode {
 public:
  static constexpr std::string_view kIf = "if";
  static constexpr std::string_view kElse = "else";
  static constexpr std::string_view kDescription =
      "Ticks the child when the `if` script holds, else returns `else` (default FAILURE). A "
      "started child runs to completion without re-checking. Halting halts the child.";
  static PortList Ports() {
    return {InputPort<std::string>(kIf, "script that must hold to tick the child"),
            InputPort<NodeStatus>(kElse, "FAILURE", "status returned when `if` does not hold")};
  }

  Precondition(std::string name, const NodeConfig& config);

 private:
  NodeStatus Tick() override;

  Script condition_;
  Input<NodeStatus> else_;
  bool child_running_ = false;
};

}  // namespace talon::bt
