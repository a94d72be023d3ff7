#pragma once

#include "bt/core/decorator_node.hpp"

namespace talon::bt {

/// FAILURE whenever the child finishes, whatever it returned; RUNNING while it runs.
/// Halting halts the child.
class ForceFailure : public DecoratorNode {
 public:
  static constexpr std::string_view kDescription =
      "FAILURE whenever the child finishes; RUNNING while it runs. Halting halts the child.";
  ForceFailure(std::string name, const NodeConfig& config)
      : DecoratorNode(std::move(name), config) {}

 private:
  NodeStatus Tick() override;
};

}  // namespace talon::bt
