#pragma once

#include "bt/core/node_factory.hpp"

namespace talon::tools {

/// Every node type the `talon` command knows: the engine's built-ins and the mission leaves.
bt::NodeFactory MakeNodeFactory();

/// The same types, but the mission leaves have no implementation, so a dry run (which stubs
/// unimplemented types) scripts them instead of needing a vehicle. Their ports still validate.
bt::NodeFactory MakeDryRunNodeFactory();

}  // namespace talon::tools
