#pragma once

#include "bt/actions/status_script.hpp"
#include "bt/core/condition_node.hpp"
#include "bt/core/ports.hpp"

namespace talon::bt {

/// A scripted condition for tests and dry runs: returns the statuses listed in `script`
/// (SUCCESS or FAILURE), one per tick, repeating the last. It never rewinds.
class TestCondition : public ConditionNode {
 public:
  static constexpr std::string_view kScript = "script";
  static constexpr std::string_view kDescription =
      "Returns the statuses listed in `script` (SUCCESS/FAILURE) one per tick, the last "
      "repeating.";
  static PortList Ports() {
    return {InputPort<std::string>(kScript, "SUCCESS", "statuses to return, comma-separated")};
  }

  TestCondition(std::string name, const NodeConfig& config);

 private:
  bool Check() override { return script_.Next() == NodeStatus::kSuccess; }

  StatusScript script_;
};

}  // namespace talon::bt
