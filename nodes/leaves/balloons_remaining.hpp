#pragma once

#include "bt/core/condition_node.hpp"
#include "bt/core/ports.hpp"

namespace talon::nodes {

/// SUCCESS while fewer balloons are believed popped than the mission expects (the
/// competition states how many there are).
class BalloonsRemaining : public bt::ConditionNode {
 public:
  static constexpr std::string_view kDescription =
      "Fewer balloons believed popped than the arena holds.";
  static bt::PortList Ports();
  BalloonsRemaining(std::string name, const bt::NodeConfig& config);

 private:
  bool Check() override;
};

}  // namespace talon::nodes
