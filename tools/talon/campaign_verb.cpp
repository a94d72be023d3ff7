#include "tools/talon/campaign_verb.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "bt/core/errors.hpp"
#include "bt/xml/tree_loader.hpp"
#include "tools/campaign/campaign_error.hpp"
#include "tools/campaign/campaign_report.hpp"
#include "tools/campaign/campaign_results.hpp"
#include "tools/campaign/campaign_runner.hpp"
#include "tools/campaign/kept_traces.hpp"
#include "tools/campaign/paired_comparison.hpp"
#include "tools/campaign/progress_meter.hpp"
#include "tools/campaign/run_cause.hpp"
#include "tools/campaign/run_log.hpp"
#include "tools/campaign/seed_range.hpp"
#include "tools/campaign/shard.hpp"
#include "tools/campaign/tree_aggregate.hpp"
#include "tools/mission/detector_choice.hpp"
#include "tools/mission/mission_config.hpp"
#include "tools/mission/node_catalogue.hpp"
#include "tools/talon/usage_errors.hpp"
#include "tools/talon/verb_failed.hpp"

namespace talon::tools {
namespace {

namespace fs = std::filesystem;

struct CampaignOptions {
  std::vector<std::string> trees;
  std::string scenario;
  std::string mission;
  std::string detector = "colour";
  std::string seeds;
  int jobs = 1;
  std::string out_dir = "out/campaign";
  std::string shard = "1/1";
  std::string keep_traces = "failed";
};

struct MergeOptions {
  std::vector<std::string> inputs;
  std::string out_dir;
};

[[noreturn]] void BadInput(const std::string& message) {
  std::cerr << "talon campaign: " << message << "\n";
  throw VerbFailed(2);
}

[[noreturn]] void Failed(const std::string& message) {
  std::cerr << "talon campaign: " << message << "\n";
  throw VerbFailed(1);
}

void MakeFolder(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) BadInput("cannot create the folder '" + dir + "'");
}

/// "mbzirc_single.xml seed 2: success 45.1 s", or the cause of a failure.
std::string RunLine(const RunOutcome& outcome) {
  const PlannedRun& run = *outcome.run;
  std::string line =
      fs::path(run.tree).filename().string() + " seed " + std::to_string(run.seed) + ": ";
  if (!outcome.row) return line + "no row: " + outcome.error;
  const MissionSummary& summary = outcome.row->summary;
  char time[48];
  std::snprintf(time, sizeof time, " %.1f s", summary.mission_time_s);
  if (!RunFailed(*outcome.row)) return line + summary.result + time;
  return line + summary.result + ": " + RunCause(*outcome.row);
}

/// Progress as runs finish: on a terminal a bar redrawn in place on stderr, with a line above
/// it for each failed run; otherwise a plain line per run on stdout.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(int total)
      : total_(total), tty_(isatty(fileno(stderr)) != 0), start_(Clock::now()) {}

  void Finished(const RunOutcome& outcome) {
    const Progress progress{outcome.finished, total_, ElapsedSeconds()};
    if (!tty_) {
      std::cout << PlainProgressLine(progress, RunLine(outcome)) << std::endl;
      return;
    }
    if (!outcome.row || RunFailed(*outcome.row)) {
      std::cerr << "\r\033[K" << RunLine(outcome) << "\n";
    }
    std::cerr << ProgressBar(progress) << std::flush;
    if (outcome.finished == total_) std::cerr << "\n";
  }

  double ElapsedSeconds() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
  }

 private:
  using Clock = std::chrono::steady_clock;
  int total_ = 0;
  bool tty_ = false;
  Clock::time_point start_;
};

void PrintResults(const std::vector<RunRow>& rows, const std::string& dir) {
  for (const TreeAggregate& aggregate : AggregateByTree(rows))
    std::cout << aggregate.OneLine() << "\n";
  for (const PairedComparison& comparison : CompareTrees(rows)) {
    std::cout << comparison.WinsLine() << "\n"
              << comparison.TimeLine() << "\n"
              << comparison.Verdict() << "\n";
  }
  std::cout << "wrote " << (fs::path(dir) / kAggregateJson).string() << ", "
            << (fs::path(dir) / kRunsCsv).string() << ", " << (fs::path(dir) / kReportHtml).string()
            << std::endl;
}

/// The campaign's own cost: its wall time against the missions' own (from their rows).
void PrintTimes(const CampaignRunResult& flown, double wall_s, int jobs) {
  if (flown.rows.empty()) return;
  double missions_s = 0.0;
  for (const RunRow& row : flown.rows)
    missions_s += row.summary.wall_time_s;
  char line[256];
  std::snprintf(line, sizeof line,
                "flew %zu runs in %.1f s of wall time on %d workers; the missions' own wall times "
                "sum to %.1f s, %.1f %% of wall time x workers",
                flown.rows.size(), wall_s, jobs, missions_s,
                wall_s > 0.0 ? 100.0 * missions_s / (wall_s * jobs) : 0.0);
  std::cout << line << std::endl;
}

/// Checks the command line's inputs before any flight: the files exist and the trees load.
void CheckTrees(const CampaignOptions& options) {
  for (const std::string& tree : options.trees) {
    if (!fs::is_regular_file(tree)) BadInput("no tree file '" + tree + "'");
  }
  if (!fs::is_regular_file(options.scenario)) {
    BadInput("no scenario file '" + options.scenario + "'");
  }
  const bt::NodeFactory factory = MakeNodeFactory();
  for (const std::string& tree : options.trees) {
    try {
      bt::TreeLoader(factory).LoadFile(tree);
    } catch (const bt::LoadError& error) {
      for (const auto& diagnostic : error.diagnostics())
        std::cerr << diagnostic.ToString() << '\n';
      BadInput("the tree '" + tree + "' does not load (run `talon check " + tree + "`)");
    }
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

struct CampaignPlan {
  std::vector<PlannedRun> runs;
  std::vector<RunRow> existing;
  KeepTraces keep_traces = KeepTraces::kFailed;
};

CampaignPlan Plan(const CampaignOptions& options, const std::string& runs_path) {
  CampaignPlan plan;
  try {
    const SeedRange range = ParseSeedRange(options.seeds);
    const Shard shard = ParseShard(options.shard);
    plan.keep_traces = ParseKeepTraces(options.keep_traces);
    CheckTrees(options);
    if (!options.mission.empty()) {
      try {
        LoadMissionConfig(options.mission);
      } catch (const std::invalid_argument& error) {
        throw CampaignError(error.what());
      }
    }
    try {
      ParseDetectorChoice(options.detector);
    } catch (const std::invalid_argument& error) {
      throw CampaignError(error.what());
    }
    plan.runs = PlanCampaign(options.trees, options.scenario, options.mission,
                             shard.Share(range.Seeds()), options.detector);
    plan.existing = ReadRunRows(runs_path);
  } catch (const CampaignError& error) {
    BadInput(error.what());
  }
  return plan;
}

CampaignRunResult Fly(const std::vector<PlannedRun>& todo, const CampaignOptions& options,
                      KeepTraces keep_traces, const std::string& runs_path) {
  CampaignWorkers workers;
  workers.jobs = options.jobs;
  workers.dir = options.out_dir;
  workers.keep_traces = keep_traces;
  ProgressPrinter progress(static_cast<int>(todo.size()));
  CampaignRunResult flown;
  try {
    RunLog log(runs_path);
    flown = RunCampaign(todo, workers, log,
                        [&](const RunOutcome& outcome) { progress.Finished(outcome); });
  } catch (const CampaignError& error) {
    BadInput(error.what());
  }
  PrintTimes(flown, progress.ElapsedSeconds(), std::max(1, options.jobs));
  return flown;
}

void Campaign(const CampaignOptions& options) {
  const std::string runs_path = (fs::path(options.out_dir) / kRunsJsonl).string();
  const CampaignPlan plan = Plan(options, runs_path);
  std::set<std::string> planned_keys;
  for (const PlannedRun& run : plan.runs)
    planned_keys.insert(run.key);
  std::vector<RunRow> rows = RowsOfPlan(plan.existing, planned_keys);
  std::set<std::string> done_keys;
  for (const RunRow& row : rows)
    done_keys.insert(row.key);
  std::vector<PlannedRun> todo;
  for (const PlannedRun& run : plan.runs) {
    if (done_keys.count(run.key) == 0) todo.push_back(run);
  }
  std::cout << "campaign: " << plan.runs.size() << " runs (" << options.trees.size() << " trees, "
            << plan.runs.size() / std::max<std::size_t>(1, options.trees.size()) << " seeds, shard "
            << options.shard << "); " << rows.size() << " already in " << runs_path << ", flying "
            << todo.size() << " in " << options.jobs << " worker processes" << std::endl;
  if (plan.existing.size() > rows.size()) {
    std::cout << "note: " << plan.existing.size() - rows.size() << " rows of " << runs_path
              << " belong to no run of this campaign (another tree, scenario, seed or Talon "
                 "version); they are kept but left out of the aggregate\n";
  }
  MakeFolder(options.out_dir);
  const CampaignRunResult flown = Fly(todo, options, plan.keep_traces, runs_path);
  if (flown.setup_error) BadInput(*flown.setup_error);
  if (flown.write_error) Failed(*flown.write_error);
  rows.insert(rows.end(), flown.rows.begin(), flown.rows.end());
  try {
    WriteCampaignResults(options.out_dir, rows);
  } catch (const CampaignError& error) {
    Failed(error.what());
  }
  PrintResults(rows, options.out_dir);
  if (flown.errors > 0) {
    Failed(std::to_string(flown.errors) +
           " runs were interrupted and have no row; rerun the campaign to fly them");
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
    CopyKeptTraces(options.inputs, options.out_dir);
    WriteRunRows(out_runs.string(), rows);
    WriteCampaignResults(options.out_dir, rows);
  } catch (const CampaignError& error) {
    BadInput(error.what());
  }
  std::cout << "merged " << rows.size() << " runs from " << options.inputs.size()
            << " folders into " << out_runs.string() << "\n";
  PrintResults(rows, options.out_dir);
}

/// The campaign verbs' own command line, parsed apart from the rest of `talon` so that a
/// usage error exits 2, like every other bad input of a campaign, with CLI11's message.
struct CampaignCommandLine {
  CLI::App app{
      "Fly trees over a range of seeds of a scenario; per-run rows, statistics, "
      "comparison and report",
      "talon campaign"};
  CampaignOptions campaign;
  MergeOptions merge;
  CLI::App* merge_verb = nullptr;

  CampaignCommandLine() {
    app.add_option("--tree", campaign.trees, "mission tree XML; repeat to compare trees");
    app.add_option("--scenario", campaign.scenario, "scenario XML, flown once per seed");
    app.add_option("--mission", campaign.mission,
                   "mission configuration JSON: balloon colours and count (default: five green)");
    app.add_option("--detector", campaign.detector,
                   "balloon detector: colour, or dnn:MODEL.onnx (as for talon run); part of each "
                   "run's key and recorded in its row")
        ->capture_default_str();
    app.add_option("--seeds", campaign.seeds, "seed range A..B, inclusive (e.g. 1..200)");
    app.add_option("-j,--jobs", campaign.jobs, "missions flown at once, one worker process each")
        ->check(CLI::Range(1, 256));
    app.add_option("--out", campaign.out_dir,
                   "results folder: runs.jsonl, runs.csv, aggregate.json, report.html, traces/ "
                   "(default: out/campaign); a rerun skips the runs already in it");
    app.add_option("--shard", campaign.shard,
                   "K/N: fly only the K-th of N contiguous shares of the seeds (default 1/1)");
    app.add_option("--keep-traces", campaign.keep_traces,
                   "failed (default): keep the traces of failed runs only; all: of every run");
    merge_verb = app.add_subcommand(
        "merge", "Merge shard folders' runs.jsonl and traces into one folder, with its report");
    merge_verb->add_option("folders", merge.inputs, "campaign folders to merge")->required();
    merge_verb->add_option("--out", merge.out_dir, "the merged folder")->required();
    RequireFiniteNumbers(app);
  }

  void Run(std::vector<std::string> arguments) {
    std::reverse(arguments.begin(), arguments.end());  // CLI11 takes them last first.
    try {
      app.parse(arguments);
    } catch (const CLI::ParseError& error) {
      const int code = ExitOnUsageError(app, error, "talon campaign");
      if (code == 0) return;  // --help
      throw VerbFailed(code);
    }
    if (merge_verb->parsed()) return Merge(merge);
    if (campaign.trees.empty()) BadInput("give at least one --tree FILE");
    if (campaign.scenario.empty()) BadInput("give --scenario FILE");
    if (campaign.seeds.empty()) BadInput("give --seeds A..B");
    Campaign(campaign);
  }
};

}  // namespace

void AddCampaignVerb(CLI::App& app) {
  CLI::App* verb = app.add_subcommand(
      "campaign",
      "Fly trees over a range of seeds of a scenario; statistics, comparison and an HTML report "
      "(`talon campaign --help` for its options)");
  // Everything after `campaign` goes to CampaignCommandLine, help included.
  verb->prefix_command();
  verb->set_help_flag();
  verb->callback([verb] { CampaignCommandLine().Run(verb->remaining()); });
}

}  // namespace talon::tools
