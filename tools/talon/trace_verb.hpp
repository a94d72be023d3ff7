#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon trace export TRACE.jsonl [--perfetto OUT.json] [--btlog OUT.btlog [--uav K]]`:
/// Chrome trace-event JSON for ui.perfetto.dev, and BehaviorTree.CPP's FileLogger2 log that
/// Groot2 replays (one UAV's tree per file).
void AddTraceVerb(CLI::App& app);

}  // namespace talon::tools
