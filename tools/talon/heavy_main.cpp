// `libexec/talon-heavy`: every verb, linked with all the libraries they use (OpenCV's imgcodecs,
// videoio and dnn, and through them some 250 shared libraries). Users type `talon`, which runs
// the light verbs itself and hands every other command line here (main.cpp).
#include <CLI/CLI.hpp>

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
#include "talon_app.hpp"
#include "test_verb.hpp"
#include "trace_verb.hpp"
#include "view_verb.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  talon::tools::ConfigureTalonApp(app);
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
  return talon::tools::RunTalonApp(app, argc, argv);
}
