#pragma once

#include "bt/core/decorator_node.hpp"

namespace talon::bt {

/// SUCCESS when the child fails, FAILURE when it succeeds, RUNNING while it runs.
/// Halting halts the child.
class Inverter : public DecoratorNode {
 public:
  static constexpr std::string_view kDescription =
      "SUCCESS when the child fails, FAILURE when it succeeds, RUNNING while it runs. Halting "
      "halts the child.";
  Inverter(std::string name, const NodeConfig& config) : DecoratorNode(std::move(name), config) {}

 private:
  NodeStatus Tick() override;
};

}  // namespace talon::bt
