#pragma once

#include "bt/core/decorator_node.hpp"
#include "bt/core/ports.hpp"

namespace talon::bt {

/// Waits `delay_msec` milliseconds of mission time, then ticks the child.
/// RUNNING while waiting; then the child's result. Halting halts the child and restarts the
/// wait next time.
class Delay : public DecoratorNode {
 public:
  static constexpr std::string_view kDelayMsec = "delay_msec";
  static constexpr std::string_view kDescription =
      "Waits delay_msec milliseconds of mission time (RUNNING), then ticks the child and returns "
      "its result. Halting halts the child and restarts the wait.";
  static PortList Ports() {
    return {InputPort<unsigned>(kDelayMsec, "wait before ticking the child, in milliseconds")};
  }

  Delay(std::string name, const NodeConfig& config);

 private:
  NodeStatus Tick() override;
  void Halt() override;

  Input<unsigned> delay_msec_;
  double started_s_ = 0.0;
  bool started_ = false;
};

}  // namespace talon::bt
