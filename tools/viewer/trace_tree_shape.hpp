#pragma once

#include "tools/viewer/trace_file.hpp"

namespace talon::viewer {

/// The deepest tree a trace may describe. The engine builds none deeper than 1000 levels
/// (bt::TreeBuilder); twice that leaves room for SubTree levels, and bounds the recursion of
/// the terminal view and the .btlog export, which descend once per level.
inline constexpr int kMaxTraceTreeDepth = 2000;

/// Links a header's nodes into one tree: fills `index_of_uid` and each node's `parent_uid`.
/// Throws TraceFormatError (the message names the uids) unless uids are unique, every child
/// is listed, no node is its own child or the child of two, there is one root, and every node
/// is reached from it within kMaxTraceTreeDepth levels. A cycle is a set of nodes the root
/// does not reach. Iterative and linear: the header is not trusted to be shallow or small.
void LinkTraceTree(TraceRun& run);

}  // namespace talon::viewer
