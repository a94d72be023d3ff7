#pragma once

#include "bt/actions/status_script.hpp"
#include "bt/core/action_node.hpp"
#include "bt/core/ports.hpp"

namespace talon::bt {

/// A scripted action for tests and dry runs: returns the statuses listed in `script`, one per
/// tick, repeating the last. Halting rewinds the list and resets the node to IDLE; finishing
/// or being reset by a parent does not rewind it.
class TestAction : public ActionNode {
 public:
  static constexpr std::string_view kScript = "script";
  static constexpr std::string_view kDescription =
      "Returns the statuses listed in `script` (e.g. RUNNING,RUNNING,SUCCESS) one per tick, the "
      "last repeating. Halting rewinds the list.";
  static PortList Ports() {
    return {InputPort<std::string>(kScript, "SUCCESS", "statuses to return, comma-separated")};
  }

  TestAction(std::string name, const NodeConfig& config);

 private:
  NodeStatus Tick() override { return script_.Next(); }
  void Halt() override {
    script_.Rewind();
    ResetStatus();
  }

  StatusScript script_;
};

}  // namespace talon::bt
