#pragma once

#include "bt/core/decorator_node.hpp"

namespace talon::bt {

/// SUCCESS whenever the child finishes, whatever it returned; RUNNING while it runs.
/// Halting halts the child.
class ForceSuccess : public DecoratorNode {
 public:
  static constexpr std::string_view kDescription =
      "SUCCESS whenever the child finishes; RUNNING while it runs. Halting halts the child.";
  ForceSuccess(std::string name, const NodeConfig& config)
      : DecoratorNode(std::move(name), config) {}

 private:
  NodeStatus Tick() override;
};

}  // namespace talon::bt
