#include "bt/actions/script_action.hpp"

#include "bt/actions/script_code.hpp"

namespace talon::bt {

ScriptAction::ScriptAction(std::string name, const NodeConfig& config)
    : SyncActionNode(std::move(name), config), script_(CompileScriptPort(config, kCode)) {}

NodeStatus ScriptAction::OnTick() {
  script_.Execute();
  return NodeStatus::kSuccess;
}

}  // namespace talon::bt
