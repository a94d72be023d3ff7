#pragma once

#include <string>

#include "tools/campaign/run_row.hpp"

namespace talon::tools {

/// Results a campaign gives a run whose worker process did not report a mission summary
/// (beside the mission's own: success, timeout, crash, tree_failure, incomplete).
inline constexpr const char* kWorkerCrash = "worker_crash";  ///< Killed by a signal.
inline constexpr const char* kWorkerError = "worker_error";  ///< Stopped on an exception.

/// True when a run is worth looking at: it did not pop every balloon, or it popped them all
/// but really left the geofence. Its trace is kept and the report links it.
bool RunFailed(const RunRow& row);

/// One line saying why a run failed, from its summary: "timeout at 300.0 s with 2 of 5
/// balloons left", "UAV crash at 41.2 s (3 of 5 popped)", "tree failure at Root/Intercept:
/// lost the target", "worker process crashed: signal 11 (SIGSEGV)", with "; 2 geofence
/// violations (max 1.3 m out)" added when the UAV left the fence. Empty for a clean success.
std::string RunCause(const RunRow& row);

}  // namespace talon::tools
