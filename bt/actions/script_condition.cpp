#include "bt/actions/script_condition.hpp"

#include "bt/actions/script_code.hpp"

namespace talon::bt {

ScriptCondition::ScriptCondition(std::string name, const NodeConfig& config)
    : ConditionNode(std::move(name), config), script_(CompileScriptPort(config, kCode)) {}

}  // namespace talon::bt
