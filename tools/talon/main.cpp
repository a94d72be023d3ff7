// The `talon` command: one verb per task (check, dry-run, nodes, plan, detect, snapshot, ...).
// Wiring only; the work is done by the libraries.
#include <CLI/CLI.hpp>
#include <iostream>

#include "bt/core/errors.hpp"
#include "campaign_verb.hpp"
#include "check_verb.hpp"
#include "dataset_verb.hpp"
#include "detect_verb.hpp"
#include "dry_run_verb.hpp"
#include "evaluate_verb.hpp"
#include "nodes_verb.hpp"
#include "plan_verb.hpp"
#include "run_verb.hpp"
#include "snapshot_verb.hpp"
#include "test_verb.hpp"
#include "trace_verb.hpp"
#include "usage_errors.hpp"
#include "verb_failed.hpp"
#include "view_verb.hpp"

int main(int argc, char** argv) {
  CLI::App app{"talon: behaviour-tree missions for UAV interception"};
  app.set_version_flag("--version", std::string("talon ") + TALON_VERSION);
  app.require_subcommand(1);
  talon::tools::AddCampaignVerb(app);
  talon::tools::AddCheckVerb(app);
  talon::tools::AddDatasetVerb(app);
  talon::tools::AddDetectVerb(app);
  talon::tools::AddDryRunVerb(app);
  talon::tools::AddEvaluateVerb(app);
  talon::tools::AddNodesVerb(app);
  talon::tools::AddPlanVerb(app);
  talon::tools::AddRunVerb(app);
  talon::tools::AddSnapshotVerb(app);
  talon::tools::AddTestVerb(app);
  talon::tools::AddTraceVerb(app);
  talon::tools::AddViewVerb(app);
  talon::tools::RequireFiniteNumbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return talon::tools::ExitOnUsageError(app, error, "talon");
  } catch (const talon::tools::VerbFailed& failed) {
    return failed.code;
  } catch (const talon::bt::LoadError& error) {
    for (const auto& diagnostic : error.diagnostics())
      std::cerr << diagnostic.ToString() << '\n';
    return 1;
  } catch (const std::exception& error) {
    std::cerr << "talon: error: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
