#pragma once

#include <nlohmann/json.hpp>

#include "tools/viewer/trace_file.hpp"

namespace talon::viewer {

/// The trace as Chrome trace-event JSON (ui.perfetto.dev, chrome://tracing): one process per
/// UAV, one thread per node holding its RUNNING spans ("X" events; a span still open at the
/// end closes at the last tick), instant events for failures, and a counter ("C") per
/// numeric or boolean blackboard entry. Times are mission time in microseconds.
nlohmann::json ToPerfetto(const Trace& trace);

}  // namespace talon::viewer
