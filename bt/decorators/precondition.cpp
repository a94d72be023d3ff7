#include "bt/decorators/precondition.hpp"

#include "bt/actions/script_code.hpp"

namespace talon::bt {

Precondition::Precondition(std::string name, const NodeConfig& config)
    : DecoratorNode(std::move(name), config),
      condition_(CompileScriptPort(config, kIf)),
      else_(config, kElse) {}

NodeStatus Precondition::Tick() {
  if (child_running_ || condition_.ExecuteAsCondition()) {
    child_running_ = true;
    const NodeStatus child_status = child_->ExecuteTick();
    if (IsCompleted(child_status)) {
      // Reset before this node reports its own status, in BehaviorTree.CPP's order.
      ResetChild();
      child_running_ = false;
    }
    return child_status;
  }
  return else_.Get();
}

}  // namespace talon::bt
