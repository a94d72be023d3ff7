#pragma once

#include <string>

#include "bt/core/tree_node.hpp"
#include "nodes/mission/mission_context.hpp"

namespace talon::nodes {

/// The mission a leaf runs in. A bt::RuntimeError when the tree ticks without one (a dry
/// run with the leaf unstubbed), which the tree reports as a fault of that leaf.
MissionContext& MissionOf(const bt::TreeNode& node);

/// The belief a target port names; a bt::RuntimeError naming the id when there is none.
BelievedBalloon& TargetOf(MissionContext& mission, int target_id);

}  // namespace talon::nodes
