#include "tools/campaign/campaign_runner.hpp"

#include <filesystem>
#include <map>
#include <set>

#include "sim/scenario_error.hpp"
#include "sim/scenario_loader.hpp"
#include "tools/campaign/campaign_error.hpp"
#include "tools/campaign/campaign_worker.hpp"
#include "tools/campaign/child_process.hpp"
#include "tools/campaign/run_key.hpp"
#include "tools/mission/detector_choice.hpp"

namespace talon::tools {

namespace fs = std::filesystem;

std::vector<PlannedRun> PlanCampaign(const std::vector<std::string>& trees,
                                     const std::string& scenario, const std::string& mission,
                                     const std::vector<std::uint64_t>& seeds,
                                     const std::string& detector) {
  const std::string scenario_bytes = ReadFileBytes(scenario, "scenario");
  const std::string mission_bytes =
      mission.empty() ? std::string() : ReadFileBytes(mission, "mission configuration");
  std::string detector_bytes;
  if (detector != "colour") {
    detector_bytes = detector;
    if (const std::optional<std::string> model_path = DnnModelPathOf(detector)) {
      detector_bytes += '\n' + ReadFileBytes(*model_path, "detector model");
    }
  }
  std::map<std::uint64_t, double> wind_by_seed_m_s;
  for (const std::uint64_t seed : seeds) {
    try {
      wind_by_seed_m_s[seed] = sim::LoadScenario(scenario, seed).wind.mean_speed_m_s;
    } catch (const sim::ScenarioError& error) {
      throw CampaignError(std::string(error.what()) + " (seed " + std::to_string(seed) + ")");
    }
  }
  std::map<std::string, std::string> tree_by_name;
  std::vector<PlannedRun> plan;
  for (const std::string& tree : trees) {
    const std::string name = fs::path(tree).filename().string();
    const auto [seen, inserted] = tree_by_name.emplace(name, tree);
    if (!inserted) {
      throw CampaignError(seen->second == tree
                              ? "tree '" + tree + "' is given twice"
                              : "trees '" + seen->second + "' and '" + tree +
                                    "' have the same file name; kept traces and the report name "
                                    "a tree by its file name: copy one under another name");
    }
    const std::string tree_bytes = ReadFileBytes(tree, "tree");
    for (const std::uint64_t seed : seeds) {
      plan.push_back(
          {tree, scenario, mission, seed,
           RunKey(tree_bytes, scenario_bytes, seed, TALON_VERSION, mission_bytes, detector_bytes),
           detector, wind_by_seed_m_s.at(seed)});
    }
  }
  return plan;
}

namespace {

struct WorkInFlight {
  const PlannedRun* run = nullptr;
  WorkerRequest request;
};

fs::path WorkFolder(const std::string& dir) {
  return fs::path(dir) / ".work";
}

WorkerRequest RequestFor(const PlannedRun& run, const std::string& dir) {
  const fs::path work = WorkFolder(dir);
  return {run.tree,
          run.scenario,
          run.mission,
          run.detector,
          run.seed,
          (work / (run.key + ".result.json")).string(),
          (work / (run.key + ".trace.jsonl")).string()};
}

/// The row of a finished worker, or the outcome's error when it has none.
RunOutcome Finish(const WorkInFlight& work, const WorkerExit& exit, CampaignRunResult& result) {
  RunOutcome outcome;
  outcome.run = work.run;
  const WorkerReport report = ReadWorkerReport(work.request.result_path, exit);
  std::error_code ignored;
  fs::remove(work.request.result_path, ignored);
  if (report.kind == WorkerReport::Kind::kSetupError) {
    if (!result.setup_error) {
      result.setup_error =
          "cannot fly " + work.run->tree + " on " + work.run->scenario + ": " + report.message;
    }
    outcome.error = report.message;
    return outcome;
  }
  if (report.kind == WorkerReport::Kind::kInterrupted) {
    outcome.error = report.message;
    return outcome;
  }
  nlohmann::json row = report.summary;
  row["key"] = work.run->key;
  row["tree"] = work.run->tree;
  row["scenario"] = work.run->scenario;
  row["seed"] = work.run->seed;
  row["talon_version"] = TALON_VERSION;
  row["wind_mean_speed_m_s"] = work.run->wind_mean_speed_m_s;
  row["detector"] = work.run->detector;
  try {
    outcome.row = RunRowFromJson(row);
  } catch (const CampaignError& error) {
    outcome.error = std::string("the worker's report is not a mission summary: ") + error.what();
  }
  return outcome;
}

}  // namespace

CampaignRunResult RunCampaign(const std::vector<PlannedRun>& runs, const CampaignWorkers& workers,
                              RunLog& log,
                              const std::function<void(const RunOutcome&)>& on_finished) {
  CampaignRunResult result;
  if (runs.empty()) return result;
  std::error_code error;
  fs::remove_all(WorkFolder(workers.dir), error);  // Left by an interrupted campaign.
  fs::create_directories(WorkFolder(workers.dir), error);
  if (error) {
    result.write_error =
        "cannot create '" + WorkFolder(workers.dir).string() + "': " + error.message();
    return result;
  }
  std::map<pid_t, WorkInFlight> in_flight;
  std::size_t next = 0;
  int finished = 0;
  const auto refill = [&] {
    while (!result.setup_error && !result.write_error && next < runs.size() &&
           static_cast<int>(in_flight.size()) < std::max(1, workers.jobs)) {
      WorkInFlight work{&runs[next], RequestFor(runs[next], workers.dir)};
      try {
        const WorkerRequest request = work.request;
        in_flight.emplace(ForkChild([request] { return RunWorker(request); }), std::move(work));
        ++next;
      } catch (const CampaignError& fork_error) {
        result.write_error = fork_error.what();
      }
    }
  };
  for (refill(); !in_flight.empty(); refill()) {
    const EndedChild ended = WaitForAnyChild();
    const auto found = in_flight.find(ended.pid);
    if (found == in_flight.end()) continue;  // Not a worker of ours.
    const WorkInFlight work = found->second;
    in_flight.erase(found);
    RunOutcome outcome = Finish(work, ended.exit, result);
    refill();
    outcome.finished = ++finished;
    try {
      if (outcome.row) {
        KeepOrDropTrace(workers.dir, *outcome.row, work.request.trace_path, workers.keep_traces);
        log.Append(*outcome.row);
        result.rows.push_back(*outcome.row);
      } else {
        fs::remove(work.request.trace_path, error);
        ++result.errors;
      }
    } catch (const CampaignError& write_error) {
      // Nothing more could be kept: start no new worker, let those running finish.
      if (!result.write_error) result.write_error = write_error.what();
    }
    on_finished(outcome);
  }
  fs::remove_all(WorkFolder(workers.dir), error);
  return result;
}

}  // namespace talon::tools
