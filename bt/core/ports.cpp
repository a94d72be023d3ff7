#include "bt/core/ports.hpp"

#include "bt/core/node_manifest.hpp"

namespace talon::bt::detail {

void ThrowUndeclaredPort(const NodeConfig& config, std::string_view port_name) {
  // A programming error in a node type, not in a tree: the node reads a port it never
  // declared in Ports().
  throw std::logic_error("node type '" + config.registration_id() + "' reads port '" +
                         std::string(port_name) + "' that its Ports() does not declare");
}

void ThrowPortReadError(const PortBinding& binding, const std::string& reason) {
  std::string source = binding.entry != nullptr ? "blackboard key '" + binding.entry->key() + "'"
                                                : "value '" + std::string(binding.text) + "'";
  throw RuntimeError("cannot read input port '" + binding.port->name + "' from " + source + ": " +
                     reason);
}

const PortBinding& FindBinding(const NodeConfig& config, std::string_view port_name) {
  const PortBinding* binding = config.FindPort(port_name);
  if (binding == nullptr) ThrowUndeclaredPort(config, port_name);
  return *binding;
}

}  // namespace talon::bt::detail
