#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tools/campaign/run_log.hpp"
#include "tools/campaign/run_row.hpp"

namespace talon::tools {

/// One mission a campaign is to fly, and the key its row is stored under.
struct PlannedRun {
  std::string tree;
  std::string scenario;
  std::uint64_t seed = 0;
  std::string key;
};

/// Every (tree, seed) of a campaign, tree by tree in the order given, seeds in order, keyed
/// by RunKey over the files' bytes, the seed and TALON_VERSION. Throws CampaignError when a
/// file cannot be read or a tree is given twice.
std::vector<PlannedRun> PlanCampaign(const std::vector<std::string>& trees,
                                     const std::string& scenario,
                                     const std::vector<std::uint64_t>& seeds);

/// What became of one planned run: its row, or why it has none.
struct RunOutcome {
  const PlannedRun* run = nullptr;
  std::optional<RunRow> row;  ///< Flown and appended to the log.
  std::string error;          ///< The mission stopped on an error; no row, a rerun retries it.
  int finished = 0;           ///< Runs finished so far, this one included.
};

/// What a campaign flew.
struct CampaignRunResult {
  std::vector<RunRow> rows;  ///< In the order they finished.
  int errors = 0;
  /// RunMission refused the input (a tree that does not load): flying stopped.
  std::optional<std::string> setup_error;
  std::optional<std::string> write_error;  ///< runs.jsonl could not be written: flying stopped.
};

/// Flies `runs` on `jobs` threads, each taking the next unflown run (a mission owns its
/// World, tree and platform, so missions share nothing), appends each finished run's row to
/// `log` at once, and calls `on_finished` (under a lock, one call at a time) after each.
CampaignRunResult RunCampaign(const std::vector<PlannedRun>& runs, int jobs, RunLog& log,
                              const std::function<void(const RunOutcome&)>& on_finished);

}  // namespace talon::tools
