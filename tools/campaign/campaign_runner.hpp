#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tools/campaign/kept_traces.hpp"
#include "tools/campaign/run_log.hpp"
#include "tools/campaign/run_row.hpp"

namespace talon::tools {

/// One mission a campaign is to fly, and the key its row is stored under.
struct PlannedRun {
  std::string tree;
  std::string scenario;
  /// The mission configuration file (balloon colours and count); empty: the defaults.
  std::string mission;
  std::uint64_t seed = 0;
  std::string key;
  /// --detector: "colour" or "dnn:MODEL.onnx".
  std::string detector = "colour";
  /// The scenario's mean wind for this seed, as LoadScenario resolves it: recorded in the
  /// row so the report can plot success against wind.
  double wind_mean_speed_m_s = 0.0;
};

/// Every (tree, seed) of a campaign, tree by tree in the order given, seeds in order, keyed
/// by RunKey over the files' bytes, the seed and TALON_VERSION (and the detector's text and
/// model bytes unless it is "colour"). Loads the scenario once per seed (for its wind). Throws
/// CampaignError when a file cannot be read, the scenario does not load for a seed, or two
/// trees have the same file name (given twice, or from two folders: kept traces and the report
/// name a tree by its file name). The detector text is checked by the caller.
std::vector<PlannedRun> PlanCampaign(const std::vector<std::string>& trees,
                                     const std::string& scenario, const std::string& mission,
                                     const std::vector<std::uint64_t>& seeds,
                                     const std::string& detector = "colour");

/// How many workers at once and where their files go.
struct CampaignWorkers {
  int jobs = 1;     ///< Worker processes at once.
  std::string dir;  ///< The campaign folder: DIR/.work/ (reports, traces in flight), DIR/traces/.
  KeepTraces keep_traces = KeepTraces::kFailed;
};

/// What became of one planned run: its row, or why it has none.
struct RunOutcome {
  const PlannedRun* run = nullptr;
  std::optional<RunRow> row;  ///< Flown (or crashed) and appended to the log.
  std::string error;          ///< The worker was interrupted; no row, a rerun retries it.
  int finished = 0;           ///< Runs finished so far, this one included.
};

/// What a campaign flew.
struct CampaignRunResult {
  std::vector<RunRow> rows;  ///< In the order they finished.
  int errors = 0;            ///< Runs without a row (interrupted workers).
  /// A worker refused the input (a tree that does not load): no new worker was started.
  std::optional<std::string> setup_error;
  /// runs.jsonl could not be written, or a worker could not start: flying stopped.
  std::optional<std::string> write_error;
};

/// Flies `runs` in worker processes, `workers.jobs` at once, each run in a child of its own
/// (ForkChild running RunWorker; a crash costs one run: it becomes a kWorkerCrash row). Appends
/// each finished run's row to `log` at once, keeps or drops its trace (KeepOrDropTrace), and calls
/// `on_finished` after each, in the order they finish. A finished worker's slot is refilled before
/// that work (a kept trace's viewer page takes about a second), so no slot waits on it. The caller
/// must have no other threads (ForkChild). Rows do not depend on the order: each is a function of
/// its (tree, scenario, seed) alone, whatever `jobs` is.
CampaignRunResult RunCampaign(const std::vector<PlannedRun>& runs, const CampaignWorkers& workers,
                              RunLog& log,
                              const std::function<void(const RunOutcome&)>& on_finished);

}  // namespace talon::tools
