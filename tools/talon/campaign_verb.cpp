#include "tools/talon/campaign_verb.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "sim/scenario_error.hpp"
#include "sim/scenario_loader.hpp"
#include "tools/campaign/campaign_error.hpp"
#include "tools/campaign/campaign_results.hpp"
#include "tools/campaign/campaign_runner.hpp"
#include "tools/campaign/run_log.hpp"
#include "tools/campaign/seed_range.hpp"
#include "tools/campaign/shard.hpp"
#include "tools/campaign/tree_aggregate.hpp"
#include "tools/talon/verb_failed.hpp"

namespace talon::tools {
namespace {

namespace fs = std::filesystem;

struct CampaignOptions {
  std::vector<std::string> trees;
  std::string scenario;
  std::string seeds;
  int jobs = 1;
  std::string out_dir = "out/campaign";
  std::string shard = "1/1";
};

struct MergeOptions {
  std::vector<std::string> inputs;
  std::string out_dir;
};

[[noreturn]] void BadInput(const std::string& message) {
  std::cerr << "talon campaign: " << message << "\n";
  throw VerbFailed(2);
}

void MakeFolder(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) BadInput("cannot create the folder '" + dir + "'");
}

std::string ProgressLine(const RunOutcome& outcome, std::size_t total) {
  const PlannedRun& run = *outcome.run;
  const std::string tree = fs::path(run.tree).filename().string();
  char head[64];
  std::snprintf(head, sizeof head, "[%d/%zu] ", outcome.finished, total);
  std::string line = head + tree + " seed " + std::to_string(run.seed) + ": ";
  if (!outcome.row) return line + "error: " + outcome.error;
  char result[128];
  std::snprintf(result, sizeof result, "%s %.1f s", outcome.row->summary.result.c_str(),
                outcome.row->summary.mission_time_s);
  return line + result;
}

void PrintAggregates(const std::vector<RunRow>& rows, const std::string& dir) {
  for (const TreeAggregate& aggregate : AggregateByTree(rows))
    std::cout << aggregate.OneLine() << "\n";
  std::cout << "wrote " << (fs::path(dir) / kAggregateJson).string() << ", "
            << (fs::path(dir) / kRunsCsv).string() << std::endl;
}

/// Checks the command line's inputs before any flight: trees exist, the scenario loads.
void CheckInputs(const CampaignOptions& options, const SeedRange& range) {
  for (const std::string& tree : options.trees) {
    if (!fs::is_regular_file(tree)) BadInput("no tree file '" + tree + "'");
  }
  if (!fs::is_regular_file(options.scenario)) {
    BadInput("no scenario file '" + options.scenario + "'");
  }
  try {
    sim::LoadScenario(options.scenario, range.first);
  } catch (const sim::ScenarioError& error) {
    BadInput(error.what());
  }
}

/// Rows of `existing` whose key the plan holds, each key once.
std::vector<RunRow> RowsOfPlan(const std::vector<RunRow>& existing,
                               const std::set<std::string>& planned_keys) {
  std::vector<RunRow> rows;
  std::set<std::string> kept;
  for (const RunRow& row : existing) {
    if (planned_keys.count(row.key) > 0 && kept.insert(row.key).second) rows.push_back(row);
  }
  return rows;
}

void Campaign(const CampaignOptions& options) {
  std::vector<PlannedRun> plan;
  std::vector<RunRow> existing;
  const std::string runs_path = (fs::path(options.out_dir) / kRunsJsonl).string();
  try {
    const SeedRange range = ParseSeedRange(options.seeds);
    const Shard shard = ParseShard(options.shard);
    CheckInputs(options, range);
    plan = PlanCampaign(options.trees, options.scenario, shard.Share(range.Seeds()));
    existing = ReadRunRows(runs_path);
  } catch (const CampaignError& error) {
    BadInput(error.what());
  }
  std::set<std::string> planned_keys;
  for (const PlannedRun& run : plan)
    planned_keys.insert(run.key);
  std::vector<RunRow> rows = RowsOfPlan(existing, planned_keys);
  std::set<std::string> done_keys;
  for (const RunRow& row : rows)
    done_keys.insert(row.key);
  std::vector<PlannedRun> todo;
  for (const PlannedRun& run : plan) {
    if (done_keys.count(run.key) == 0) todo.push_back(run);
  }
  std::cout << "campaign: " << plan.size() << " runs (" << options.trees.size() << " trees, "
            << plan.size() / std::max<std::size_t>(1, options.trees.size()) << " seeds, shard "
            << options.shard << "); " << rows.size() << " already in " << runs_path << ", flying "
            << todo.size() << " on " << options.jobs << " threads" << std::endl;
  if (existing.size() > rows.size()) {
    std::cout << "note: " << existing.size() - rows.size() << " rows of " << runs_path
              << " belong to no run of this campaign (another tree, scenario, seed or Talon "
                 "version); they are kept but left out of the aggregate\n";
  }
  MakeFolder(options.out_dir);
  CampaignRunResult flown;
  try {
    RunLog log(runs_path);
    flown = RunCampaign(todo, options.jobs, log, [&](const RunOutcome& outcome) {
      std::cout << ProgressLine(outcome, todo.size()) << std::endl;
    });
  } catch (const CampaignError& error) {
    BadInput(error.what());
  }
  if (flown.setup_error) BadInput(*flown.setup_error);
  if (flown.write_error) {
    std::cerr << "talon campaign: " << *flown.write_error << "\n";
    throw VerbFailed(1);
  }
  rows.insert(rows.end(), flown.rows.begin(), flown.rows.end());
  try {
    WriteCampaignResults(options.out_dir, rows);
  } catch (const CampaignError& error) {
    std::cerr << "talon campaign: " << error.what() << "\n";
    throw VerbFailed(1);
  }
  PrintAggregates(rows, options.out_dir);
  if (flown.errors > 0) {
    std::cerr << "talon campaign: " << flown.errors
              << " missions stopped on an error and have no row; rerun to retry them\n";
    throw VerbFailed(1);
  }
}

void Merge(const MergeOptions& options) {
  std::vector<std::string> inputs = options.inputs;
  // Rows already in the output folder are merged too, so merging is incremental.
  const fs::path out_runs = fs::path(options.out_dir) / kRunsJsonl;
  if (fs::is_regular_file(out_runs)) inputs.push_back(options.out_dir);
  std::vector<RunRow> rows;
  try {
    rows = MergeRunFolders(inputs);
    MakeFolder(options.out_dir);
    WriteRunRows(out_runs.string(), rows);
    WriteCampaignResults(options.out_dir, rows);
  } catch (const CampaignError& error) {
    BadInput(error.what());
  }
  std::cout << "merged " << rows.size() << " runs from " << options.inputs.size()
            << " folders into " << out_runs.string() << "\n";
  PrintAggregates(rows, options.out_dir);
}

}  // namespace

void AddCampaignVerb(CLI::App& app) {
  auto options = std::make_shared<CampaignOptions>();
  auto merge = std::make_shared<MergeOptions>();
  CLI::App* verb = app.add_subcommand(
      "campaign", "Fly trees over a range of seeds of a scenario; per-run rows and statistics");
  verb->add_option("--tree", options->trees, "mission tree XML; repeat to compare trees");
  verb->add_option("--scenario", options->scenario, "scenario XML, flown once per seed");
  verb->add_option("--seeds", options->seeds, "seed range A..B, inclusive (e.g. 1..200)");
  verb->add_option("-j,--jobs", options->jobs, "missions flown at once, one thread each")
      ->check(CLI::Range(1, 256));
  verb->add_option("--out", options->out_dir,
                   "results folder: runs.jsonl, runs.csv, aggregate.json (default: "
                   "out/campaign); a rerun skips the runs already in it");
  verb->add_option("--shard", options->shard,
                   "K/N: fly only the K-th of N contiguous shares of the seeds (default 1/1)");
  CLI::App* merge_verb = verb->add_subcommand(
      "merge", "Merge shard folders' runs.jsonl into one folder and write its aggregate");
  merge_verb->add_option("folders", merge->inputs, "campaign folders to merge")->required();
  merge_verb->add_option("--out", merge->out_dir, "the merged folder")->required();
  merge_verb->callback([merge] { Merge(*merge); });
  verb->callback([options, merge_verb] {
    if (merge_verb->parsed()) return;
    if (options->trees.empty()) BadInput("give at least one --tree FILE");
    if (options->scenario.empty()) BadInput("give --scenario FILE");
    if (options->seeds.empty()) BadInput("give --seeds A..B");
    Campaign(*options);
  });
}

}  // namespace talon::tools
