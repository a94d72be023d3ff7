#pragma once

#include <span>

#include "bt/core/control_node.hpp"
#include "bt/core/decorator_node.hpp"

namespace talon::bt {

/// The children of any node, in order: a control node's list, a decorator's (or SubTree's)
/// one child, nothing for a leaf. Node kinds follow the base classes (NodeFactory::Register),
/// so the casts are exact.
inline std::span<TreeNode* const> ChildrenOf(const TreeNode& node) {
  switch (node.kind()) {
    case NodeKind::kControl: {
      const auto& children = static_cast<const ControlNode&>(node).children();
      return {children.data(), children.size()};
    }
    case NodeKind::kDecorator:
    case NodeKind::kSubTree: {
      TreeNode* const& child = static_cast<const DecoratorNode&>(node).child_ref();
      return child != nullptr ? std::span<TreeNode* const>(&child, 1)
                              : std::span<TreeNode* const>();
    }
    case NodeKind::kAction:
    case NodeKind::kCondition:
      break;
  }
  return {};
}

}  // namespace talon::bt
