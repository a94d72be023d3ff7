#pragma once

#include <map>

#include "tools/viewer/trace_file.hpp"

namespace talon::viewer {

/// What each node showed at one tick, and whether that tick visited it.
struct NodeDisplay {
  bt::NodeStatus status = bt::NodeStatus::kIdle;
  bool ticked = false;
};

/// Replays `run` up to tick index `k`. A node that changed during tick k shows the last
/// status other than IDLE it reached then (finished nodes are reset to IDLE before the tick
/// ends, as in BehaviorTree.CPP); any other node keeps where it ended before. The page's
/// statusAt (trace_model.mjs) follows the same rule.
std::map<int, NodeDisplay> DisplayAt(const TraceRun& run, std::size_t k);

}  // namespace talon::viewer
