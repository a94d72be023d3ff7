#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/sync_action_node.hpp"

namespace talon::bt {

/// Empties the entry named by `key`, as if it had never been written. SUCCESS.
class UnsetBlackboard : public SyncActionNode {
 public:
  static constexpr std::string_view kKey = "key";
  static constexpr std::string_view kDescription =
      "Empties the entry named by `key` (later reads fail until it is written). SUCCESS.";
  static PortList Ports() { return {InputPort<std::string>(kKey, "key to empty")}; }

  UnsetBlackboard(std::string name, const NodeConfig& config);

 private:
  NodeStatus OnTick() override;

  Entry* entry_ = nullptr;
};

}  // namespace talon::bt
