#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/stateful_action_node.hpp"

namespace talon::bt {

/// RUNNING for `msec` milliseconds of mission time, then SUCCESS (at once for 0).
/// Halting stops the wait.
class Sleep : public StatefulActionNode {
 public:
  static constexpr std::string_view kMsec = "msec";
  static constexpr std::string_view kDescription =
      "RUNNING for msec milliseconds of mission time, then SUCCESS. Halting stops the wait.";
  static PortList Ports() {
    return {InputPort<unsigned>(kMsec, "time to wait, in milliseconds of mission time")};
  }

  Sleep(std::string name, const NodeConfig& config);

 private:
  NodeStatus OnStart() override;
  NodeStatus OnRunning() override;
  void OnHalted() override {}

  Input<unsigned> msec_;
  double wake_s_ = 0.0;
};

}  // namespace talon::bt
