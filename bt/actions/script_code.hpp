#pragma once

#include <string_view>

#include "bt/core/node_config.hpp"
#include "bt/script/script.hpp"

namespace talon::bt {

/// Compiles the script written in port `port_name` against the node's blackboard. The code
/// must be written in the tree (not a `{key}`), so it is checked before the first tick;
/// a syntax error becomes a PortValueError that points at the column inside the script.
Script CompileScriptPort(const NodeConfig& config, std::string_view port_name);

}  // namespace talon::bt
