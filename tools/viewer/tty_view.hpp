#pragma once

#include <string>

#include "tools/viewer/trace_file.hpp"

namespace talon::viewer {

/// The run's tree at tick index k, one node a line as `talon dry-run` prints it:
///   [*] Sequence 'mission'
///       [✓] Script 'init'  <        (ticked at that tick)
/// preceded by a line naming the UAV, the tick, its mission time and the root's status.
std::string PrintRunAt(const TraceRun& run, std::size_t k, bool colour);

/// Every status change of `node` after mission time `from_s`, one a line:
///   tick 12  t=1.10 s  RUNNING -> FAILURE  (target lost)
std::string PrintNodeChanges(const TraceRun& run, const TraceNode& node, double from_s);

}  // namespace talon::viewer
