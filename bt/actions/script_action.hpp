#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/sync_action_node.hpp"
#include "bt/script/script.hpp"

namespace talon::bt {

/// Runs the script in `code` (assignments to the blackboard) and returns SUCCESS. A script
/// fault (reading a key never written) stops the tree with the node named.
class ScriptAction : public SyncActionNode {
 public:
  static constexpr std::string_view kCode = "code";
  static constexpr std::string_view kDescription = "Runs the script in `code` and returns SUCCESS.";
  static PortList Ports() { return {InputPort<std::string>(kCode, "statements to run")}; }

  ScriptAction(std::string name, const NodeConfig& config);

 private:
  NodeStatus OnTick() override;

  Script script_;
};

}  // namespace talon::bt
