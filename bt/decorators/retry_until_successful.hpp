#pragma once

#include "bt/decorators/loop_decorator.hpp"

namespace talon::bt {

/// Runs the child again after each failure, up to `num_attempts` times (-1: forever).
/// SUCCESS as soon as the child succeeds; FAILURE after the last failed attempt; RUNNING
/// while the child runs, and between attempts when an attempt failed at once from IDLE (the
/// next attempt then starts on the next tick, as in BehaviorTree.CPP). Halting halts the
/// child and forgets the attempts.
class RetryUntilSuccessful : public LoopDecorator<NodeStatus::kFailure> {
 public:
  static constexpr std::string_view kNumAttempts = "num_attempts";
  static constexpr std::string_view kDescription =
      "Retries the child after each failure, up to num_attempts times (-1: forever). SUCCESS "
      "when the child succeeds; FAILURE after the last attempt; RUNNING meanwhile. Halting "
      "halts the child and forgets the attempts.";
  static PortList Ports() {
    return {InputPort<int>(kNumAttempts, "attempts before giving up (-1: forever)")};
  }

  RetryUntilSuccessful(std::string name, const NodeConfig& config)
      : LoopDecorator(std::move(name), config, kNumAttempts) {}
};

}  // namespace talon::bt
