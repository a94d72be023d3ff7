#include "dry_run_verb.hpp"

#include <unistd.h>

#include <fstream>
#include <iostream>
#include <memory>

#include "bt/trace/tick_log_writer.hpp"
#include "bt/trace/tick_status_recorder.hpp"
#include "bt/trace/trace_writer.hpp"
#include "bt/trace/tree_printer.hpp"
#include "bt/xml/tree_loader.hpp"
#include "tools/mission/node_catalogue.hpp"
#include "verb_failed.hpp"

namespace talon::tools {
namespace {

struct DryRunOptions {
  std::string file;
  std::string tree_id;
  int ticks = 10;
  double rate_hz = 10.0;
  std::vector<std::string> stubs;
  std::string trace_path;
  std::string tick_log_path;
  std::vector<std::string> bb_keys;
  bool quiet = false;
};

std::unique_ptr<std::ofstream> OpenOutput(const std::string& path, const std::string& what) {
  if (path.empty()) return nullptr;
  auto out = std::make_unique<std::ofstream>(path);
  if (!*out) {
    std::cerr << "talon dry-run: cannot write " << what << " '" << path << "'\n";
    throw VerbFailed(1);
  }
  return out;
}

bt::LoadOptions MakeLoadOptions(const DryRunOptions& options) {
  bt::LoadOptions load;
  load.main_tree_id = options.tree_id;
  load.stub_unimplemented = true;
  for (const std::string& stub : options.stubs) {
    const std::size_t equals = stub.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == stub.size()) {
      std::cerr << "talon dry-run: --stub '" << stub
                << "' is not TYPE=STATUSES (e.g. --stub FlyTo=RUNNING,RUNNING,SUCCESS)\n";
      throw VerbFailed(2);
    }
    load.stubs[stub.substr(0, equals)] = stub.substr(equals + 1);
  }
  return load;
}

void RunDryRun(const DryRunOptions& options) {
  if (options.ticks < 1) {
    std::cerr << "talon dry-run: --ticks must be at least 1, got " << options.ticks << '\n';
    throw VerbFailed(2);
  }
  if (!(options.rate_hz > 0.0)) {
    std::cerr << "talon dry-run: --rate-hz must be positive\n";
    throw VerbFailed(2);
  }
  const bt::NodeFactory factory = MakeDryRunNodeFactory();
  const bt::LoadOptions load = MakeLoadOptions(options);
  for (const auto& [type, statuses] : load.stubs) {
    if (factory.Find(type) == nullptr) {
      std::cerr << "talon dry-run: --stub names unknown node type '" << type << "'"
                << bt::DidYouMean(type, factory.RegistrationIds())
                << " (types declared only in the file's TreeNodesModel are stubbed anyway)\n";
    }
  }
  bt::Tree tree = bt::TreeLoader(factory).LoadFile(options.file, load);
  auto trace_file = OpenOutput(options.trace_path, "the trace");
  auto tick_log_file = OpenOutput(options.tick_log_path, "the tick log");
  std::unique_ptr<bt::TraceWriter> trace;
  if (trace_file) {
    trace = std::make_unique<bt::TraceWriter>(
        *trace_file, tree, nlohmann::json{{"mode", "dry-run"}, {"rate_hz", options.rate_hz}});
  }
  std::unique_ptr<bt::TickLogWriter> tick_log;
  if (tick_log_file) {
    tick_log = std::make_unique<bt::TickLogWriter>(*tick_log_file, tree, options.bb_keys);
    tree.AddObserver(*tick_log);
  }
  bt::TickStatusRecorder recorder(tree);
  bt::TreePrintOptions print;
  print.colour = isatty(STDOUT_FILENO) != 0;
  int faults = 0;
  for (int tick = 1; tick <= options.ticks; ++tick) {
    const double now_s = (tick - 1) / options.rate_hz;
    const bt::NodeStatus status = tree.TickOnce(now_s);
    const bool faulted =
        tree.last_error() && tree.tick_count() == tick && status == bt::NodeStatus::kFailure;
    if (!options.quiet) {
      std::cout << "tick " << tick << "  t=" << now_s << " s  root " << bt::ToString(status) << '\n'
                << bt::PrintTree(
                       tree, [&](const bt::TreeNode& n) { return recorder.ShownStatus(n); },
                       [&](const bt::TreeNode& n) { return recorder.WasTicked(n); }, print)
                << '\n';
    }
    if (faulted && tree.last_error()) {
      std::cerr << "talon dry-run: tick " << tick << ": " << tree.last_error()->ToString() << '\n';
      ++faults;
    }
  }
  if (tick_log) tree.RemoveObserver(*tick_log);
  if (faults > 0) throw VerbFailed(1);
}

}  // namespace

void AddDryRunVerb(CLI::App& app) {
  auto options = std::make_shared<DryRunOptions>();
  CLI::App* dry_run =
      app.add_subcommand("dry-run", "Tick a tree with scripted stubs and print each tick");
  dry_run->add_option("file", options->file, "tree XML file")->required();
  dry_run->add_option("--tree", options->tree_id, "BehaviorTree ID to run (default: the main)");
  dry_run->add_option("--ticks", options->ticks, "number of ticks")->capture_default_str();
  dry_run->add_option("--rate-hz", options->rate_hz, "mission clock rate of the ticks")
      ->capture_default_str();
  dry_run->add_option("--stub", options->stubs,
                      "replace a leaf type by a scripted stub: TYPE=STATUSES, e.g. "
                      "FlyTo=RUNNING,RUNNING,SUCCESS");
  dry_run->add_option("--trace", options->trace_path, "write the JSON-lines trace here");
  dry_run->add_option("--tick-log", options->tick_log_path,
                      "write one line per tick in the BehaviorTree.CPP conformance format");
  dry_run->add_option("--bb", options->bb_keys,
                      "blackboard entry to record in the tick log (key or instance/key)");
  dry_run->add_flag("--quiet", options->quiet, "do not print the tree after each tick");
  dry_run->callback([options] { RunDryRun(*options); });
}

}  // namespace talon::tools
