#pragma once

#include <string>
#include <vector>

#include "tools/campaign/run_row.hpp"

namespace talon::tools {

/// The file names inside a campaign folder.
inline constexpr const char* kRunsJsonl = "runs.jsonl";
inline constexpr const char* kRunsCsv = "runs.csv";
inline constexpr const char* kAggregateJson = "aggregate.json";

/// Writes DIR/aggregate.json (talon version, one object per tree, TreeAggregate::ToJson, and
/// one per pair of trees, PairedComparison::ToJson), DIR/runs.csv (one row per run, sorted by
/// tree then seed, without the wall-clock fields, with its cause) and DIR/report.html
/// (MakeCampaignReport), each to a temporary file renamed into place. They depend on the rows
/// (and kept traces) only, not on their order, so they are identical whatever -j or sharding
/// was. Throws CampaignError.
void WriteCampaignResults(const std::string& dir, const std::vector<RunRow>& rows);

/// Rewrites a runs.jsonl file with `rows` sorted by tree then seed (temporary file, rename).
void WriteRunRows(const std::string& path, const std::vector<RunRow>& rows);

/// Every row of the folders' runs.jsonl files, each key once. A key found twice with the
/// same outcome (SameOutcome) is kept once; with different outcomes, or a (tree, seed) found
/// under two keys (the tree or scenario files or the Talon version differ between folders),
/// is a CampaignError naming both places. A folder without runs.jsonl is an error too.
std::vector<RunRow> MergeRunFolders(const std::vector<std::string>& dirs);

/// Throws CampaignError when two rows have the same tree and seed but different keys.
void CheckOneKeyPerTreeAndSeed(const std::vector<RunRow>& rows);

}  // namespace talon::tools
