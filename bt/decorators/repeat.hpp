#pragma once

#include "bt/decorators/loop_decorator.hpp"

namespace talon::bt {

/// Runs the child `num_cycles` times (-1: forever) while it succeeds.
/// SUCCESS after the last successful cycle; FAILURE as soon as a cycle fails; RUNNING while
/// the child runs, and between cycles when a cycle succeeded at once from IDLE (the next one
/// starts next tick); a cycle that had been RUNNING is followed by the next in the same tick.
/// Halting halts the child and forgets the count.
class Repeat : public LoopDecorator<NodeStatus::kSuccess> {
 public:
  static constexpr std::string_view kNumCycles = "num_cycles";
  static constexpr std::string_view kDescription =
      "Repeats the child num_cycles times (-1: forever) while it succeeds. SUCCESS after the "
      "last cycle; FAILURE when a cycle fails; RUNNING meanwhile. Halting halts the child and "
      "forgets the count.";
  static PortList Ports() {
    return {InputPort<int>(kNumCycles, "successful cycles to run (-1: forever)")};
  }

  Repeat(std::string name, const NodeConfig& config)
      : LoopDecorator(std::move(name), config, kNumCycles) {}
};

}  // namespace talon::bt
