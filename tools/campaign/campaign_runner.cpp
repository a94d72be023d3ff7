#include "tools/campaign/campaign_runner.hpp"

#include <algorithm>
#include <mutex>
#include <set>
#include <thread>

#include "tools/campaign/campaign_error.hpp"
#include "tools/campaign/run_key.hpp"
#include "tools/mission/mission_run.hpp"

namespace talon::tools {

std::vector<PlannedRun> PlanCampaign(const std::vector<std::string>& trees,
                                     const std::string& scenario,
                                     const std::vector<std::uint64_t>& seeds) {
  const std::string scenario_bytes = ReadFileBytes(scenario, "scenario");
  std::set<std::string> seen;
  std::vector<PlannedRun> plan;
  for (const std::string& tree : trees) {
    if (!seen.insert(tree).second) throw CampaignError("tree '" + tree + "' is given twice");
    const std::string tree_bytes = ReadFileBytes(tree, "tree");
    for (const std::uint64_t seed : seeds) {
      plan.push_back(
          {tree, scenario, seed, RunKey(tree_bytes, scenario_bytes, seed, TALON_VERSION)});
    }
  }
  return plan;
}

namespace {

RunRow FlyOne(const PlannedRun& run) {
  MissionRunRequest request;
  request.tree_path = run.tree;
  request.scenario_path = run.scenario;
  request.seed = run.seed;
  RunRow row;
  row.key = run.key;
  row.tree = run.tree;
  row.scenario = run.scenario;
  row.seed = run.seed;
  row.talon_version = TALON_VERSION;
  row.summary = RunMission(request);
  return row;
}

}  // namespace

CampaignRunResult RunCampaign(const std::vector<PlannedRun>& runs, int jobs, RunLog& log,
                              const std::function<void(const RunOutcome&)>& on_finished) {
  CampaignRunResult result;
  std::mutex mutex;
  std::size_t next = 0;
  int finished = 0;
  const auto work = [&] {
    for (;;) {
      std::size_t index = 0;
      {
        const std::lock_guard lock(mutex);
        if (result.setup_error || result.write_error || next == runs.size()) return;
        index = next++;
      }
      RunOutcome outcome;
      outcome.run = &runs[index];
      try {
        outcome.row = FlyOne(runs[index]);
        log.Append(*outcome.row);
      } catch (const MissionSetupError& error) {
        const std::lock_guard lock(mutex);
        if (!result.setup_error) {
          result.setup_error = "cannot fly " + runs[index].tree + " on " + runs[index].scenario +
                               ": " + error.what();
        }
        return;
      } catch (const CampaignError& error) {
        // The log cannot be written: nothing more could be kept, so stop.
        const std::lock_guard lock(mutex);
        if (!result.write_error) result.write_error = error.what();
        return;
      } catch (const std::exception& error) {
        // A broken invariant in one mission loses that run only; the others still fly.
        outcome.error = error.what();
      }
      const std::lock_guard lock(mutex);
      outcome.finished = ++finished;
      if (outcome.row) result.rows.push_back(*outcome.row);
      if (!outcome.error.empty()) ++result.errors;
      on_finished(outcome);
    }
  };
  const int thread_count = std::clamp<int>(jobs, 1, std::max<int>(1, runs.size()));
  std::vector<std::thread> workers;
  for (int i = 0; i < thread_count; ++i)
    workers.emplace_back(work);
  for (std::thread& worker : workers)
    worker.join();
  return result;
}

}  // namespace talon::tools
