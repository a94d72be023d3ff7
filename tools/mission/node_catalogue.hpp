#pragma once

#include "bt/core/node_factory.hpp"

namespace talon::tools {

/// Every node type the `talon` command knows: the engine's built-ins and the mission leaves.
bt::NodeFactory MakeNodeFactory();

}  // namespace talon::tools
