#pragma once

#include "bt/core/tree_node.hpp"

namespace talon::bt {

/// A leaf that implements Tick and Halt itself. Mission leaves usually derive from
/// SyncActionNode or StatefulActionNode instead, which give them simpler hooks.
class ActionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
};

}  // namespace talon::bt
