#pragma once

namespace talon::bt {

class NodeFactory;

/// Registers every engine node type (controls, decorators, leaves, SubTree).
void RegisterBuiltinNodes(NodeFactory& factory);

}  // namespace talon::bt
