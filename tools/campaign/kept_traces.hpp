#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tools/campaign/run_row.hpp"

namespace talon::tools {

/// Which runs keep their trace in DIR/traces/: the failed ones (RunFailed), or all
/// (`--keep-traces all`). A trace of a whole mission is megabytes; most runs succeed.
enum class KeepTraces { kFailed, kAll };

/// "failed" or "all"; throws CampaignError otherwise.
KeepTraces ParseKeepTraces(const std::string& text);

inline constexpr const char* kTracesFolder = "traces";

/// A kept trace's name, relative to the campaign folder, without extension:
/// "traces/mbzirc_single-17" for the tree file mbzirc_single.xml and seed 17. A campaign
/// refuses two trees of the same file name (PlanCampaign), so names do not collide.
std::string TraceBaseName(const std::string& tree, std::uint64_t seed);

/// Moves a finished run's trace from `temporary_trace` (its worker's) to
/// DIR/<TraceBaseName>.jsonl and writes the viewer page beside it (.html) when it is to be
/// kept, else deletes it. A missing temporary trace (the worker died before writing one) is
/// no error. A page that cannot be made (a trace cut short by a crash) is left out. Throws
/// CampaignError when the folder cannot be written.
void KeepOrDropTrace(const std::string& dir, const RunRow& row, const std::string& temporary_trace,
                     KeepTraces keep);

/// Copies each kept trace file (jsonl and html) of `from_dirs` into `to_dir` (merging shard
/// folders); one already there is left as it is.
void CopyKeptTraces(const std::vector<std::string>& from_dirs, const std::string& to_dir);

}  // namespace talon::tools
