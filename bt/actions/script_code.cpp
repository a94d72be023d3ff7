#include "bt/actions/script_code.hpp"

#include "bt/core/node_manifest.hpp"
#include "bt/script/script_syntax_error.hpp"

namespace talon::bt {

Script CompileScriptPort(const NodeConfig& config, std::string_view port_name) {
  const PortBinding* binding = config.FindPort(port_name);
  if (binding == nullptr) {
    throw std::logic_error("node type '" + config.registration_id() + "' has no port '" +
                           std::string(port_name) + "'");
  }
  if (binding->entry != nullptr) {
    throw PortValueError(std::string(port_name),
                         "a script must be written in the tree, not read from blackboard key '" +
                             binding->entry->key() + "'");
  }
  static const ScriptEnums kNoEnums;
  try {
    return Script::Compile(binding->text, *config.blackboard,
                           config.script_enums ? *config.script_enums : kNoEnums);
  } catch (const ScriptSyntaxError& error) {
    throw PortValueError(std::string(port_name), "script syntax error: " + error.detail(),
                         error.column());
  }
}

}  // namespace talon::bt
