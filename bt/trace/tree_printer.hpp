#pragma once

#include <functional>
#include <string>

#include "bt/core/tree.hpp"

namespace talon::bt {

/// Options for drawing a tree as text, one node a line, indented by depth:
///   [*] Sequence 'mission'
///       [✓] TakeOff 'takeoff'
///       [*] SearchArea 'search'        <- ticked
struct TreePrintOptions {
  bool colour = false;
  /// Marks nodes the last tick visited with a trailing "<".
  bool mark_ticked = true;
};

/// "✓" SUCCESS, "✕" FAILURE, "*" RUNNING, "-" IDLE, "~" SKIPPED (py_trees' marks).
std::string_view StatusMark(NodeStatus status);

/// The ANSI colour escape a terminal shows `status` in (green, red, yellow, cyan, dim IDLE).
std::string_view StatusColour(NodeStatus status);

/// Draws `tree`; `status_of` and `ticked` say what to show per node (defaults: the node's
/// current status, nothing ticked).
std::string PrintTree(const Tree& tree, const std::function<NodeStatus(const TreeNode&)>& status_of,
                      const std::function<bool(const TreeNode&)>& ticked,
                      const TreePrintOptions& options = {});

}  // namespace talon::bt
