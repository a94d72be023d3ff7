#pragma once

#include <map>
#include <string>

namespace talon::bt {

/// How a tree file becomes a Tree.
struct LoadOptions {
  /// The tree to build; empty: main_tree_to_execute, or the only tree.
  std::string main_tree_id;
  /// Replace node types that have no implementation (declared only in a TreeNodesModel or a
  /// palette) with stubs, as `talon check` and `talon dry-run` do. Leaves become scripted
  /// stubs, controls behave as Sequence, decorators pass their child's result through.
  bool stub_unimplemented = false;
  /// Leaf types to replace with a scripted stub, implemented or not: type -> statuses
  /// ("RUNNING,SUCCESS").
  std::map<std::string, std::string, std::less<>> stubs;
  /// Statuses of stubs for unimplemented actions and conditions not named in `stubs`.
  std::string default_action_stub = "RUNNING,SUCCESS";
  std::string default_condition_stub = "SUCCESS";
};

}  // namespace talon::bt
