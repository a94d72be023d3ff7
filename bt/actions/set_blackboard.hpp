#pragma once

#include "bt/core/ports.hpp"
#include "bt/core/sync_action_node.hpp"

namespace talon::bt {

/// Writes `value` (a literal, or `{key}` to copy another entry) into the entry named by
/// `output_key` (a key name, or `{key}`). Text is converted to the destination's type when it
/// has one. SUCCESS; FAILURE when a copied entry was never written.
class SetBlackboard : public SyncActionNode {
 public:
  static constexpr std::string_view kValue = "value";
  static constexpr std::string_view kOutputKey = "output_key";
  static constexpr std::string_view kDescription =
      "Writes `value` (literal or {key}) to the entry named by `output_key`, converting text to "
      "the entry's type. SUCCESS; FAILURE when the source entry is empty.";
  static PortList Ports() {
    return {InputPort<AnyType>(kValue, "value to write, or {key} to copy"),
            InOutPort<AnyType>(kOutputKey, "key to write to")};
  }

  SetBlackboard(std::string name, const NodeConfig& config);

 private:
  NodeStatus OnTick() override;

  Entry* destination_ = nullptr;
  const Entry* source_ = nullptr;
  Value literal_;
};

}  // namespace talon::bt
