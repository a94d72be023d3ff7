#include "tools/viewer/trace_statuses.hpp"

#include <algorithm>

namespace talon::viewer {

std::map<int, NodeDisplay> DisplayAt(const TraceRun& run, std::size_t k) {
  std::map<int, NodeDisplay> display;
  for (const TraceNode& node : run.nodes)
    display[node.uid] = {};
  if (run.ticks.empty()) return display;
  const std::size_t last = std::min(k, run.ticks.size() - 1);
  for (std::size_t i = 0; i < last; ++i) {
    for (const StatusChange& change : run.ticks[i].changes)
      display[change.uid].status = change.to;
  }
  const TraceTick& tick = run.ticks[last];
  std::map<int, bool> reached_non_idle;
  for (const StatusChange& change : tick.changes) {
    if (change.to != bt::NodeStatus::kIdle) {
      display[change.uid].status = change.to;
      reached_non_idle[change.uid] = true;
    } else if (!reached_non_idle[change.uid]) {
      display[change.uid].status = bt::NodeStatus::kIdle;  // halted this tick
    }
  }
  for (const int uid : tick.ticked)
    display[uid].ticked = true;
  return display;
}

}  // namespace talon::viewer
