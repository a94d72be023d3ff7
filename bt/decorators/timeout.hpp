#pragma once

#include "bt/core/decorator_node.hpp"
#include "bt/core/ports.hpp"

namespace talon::bt {

/// Gives the child `msec` milliseconds of mission time.
/// The child's result while it finishes in time; FAILURE (the child halted) on the first tick
/// at or after the deadline while it still runs. 0 means no limit. Halting halts the child and
/// stops the clock.
class Timeout : public DecoratorNode {
 public:
  static constexpr std::string_view kMsec = "msec";
  static constexpr std::string_view kDescription =
      "Gives the child msec milliseconds of mission time: its result if it finishes in time, "
      "else FAILURE with the child halted, checked at each tick. 0: no limit. Halting halts the "
      "child.";
  static PortList Ports() {
    return {InputPort<unsigned>(kMsec, "time limit in milliseconds of mission time")};
  }

  Timeout(std::string name, const NodeConfig& config);

 private:
  NodeStatus Tick() override;
  void Halt() override;

  Input<unsigned> msec_;
  double started_s_ = 0.0;
  bool started_ = false;
};

}  // namespace talon::bt
