#pragma once

#include <string>

#include "bt/actions/status_script.hpp"
#include "bt/core/action_node.hpp"

namespace talon::bt {

/// Stands in for a leaf type with no implementation (or one the user asked to stub) in
/// `talon check` and `talon dry-run`: it accepts the type's ports and returns a scripted list
/// of statuses like TestAction. Halting rewinds it.
class StubLeaf : public ActionNode {
 public:
  StubLeaf(std::string name, const NodeConfig& config, const std::string& statuses)
      : ActionNode(std::move(name), config),
        script_(statuses, "--stub", config.kind != NodeKind::kCondition) {}

 private:
  NodeStatus Tick() override { return script_.Next(); }
  void Halt() override {
    script_.Rewind();
    ResetStatus();
  }

  StatusScript script_;
};

}  // namespace talon::bt
