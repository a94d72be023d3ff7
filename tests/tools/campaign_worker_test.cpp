// Worker processes (tools/campaign/campaign_worker, child_process): how the campaign reads a
// finished child, and, flying, that a crashing child becomes a failed row while the campaign
// goes on, that failed runs keep their trace and viewer page, and that the report links them.
#include "tools/campaign/campaign_worker.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "talon_runner.hpp"
#include "test_files.hpp"
#include "tools/campaign/campaign_results.hpp"
#include "tools/campaign/run_cause.hpp"
#include "tools/campaign/run_log.hpp"

namespace talon::tools {
namespace {

using talon::tools::test::Contains;

namespace fs = std::filesystem;
using test::CommandResult;
using test::ReadText;
using test::Talon;

fs::path FreshDir(const std::string& name) {
  return test::FreshTestDir("talon_campaign_worker_test_" + name);
}

TEST(WorkerReport, ASummaryComesBackAsItWasWritten) {
  const fs::path dir = FreshDir("summary");
  std::ofstream(dir / "r.json") << R"({"summary": {"result": "success", "balloons_total": 1}})";
  const WorkerReport report = ReadWorkerReport((dir / "r.json").string(), {0, 0});
  EXPECT_EQ(report.kind, WorkerReport::Kind::kSummary);
  EXPECT_EQ(report.summary["result"], "success");
}

TEST(WorkerReport, ACrashIsAFailedRowAndAnInterruptionIsNone) {
  const fs::path dir = FreshDir("crash");
  const std::string missing = (dir / "none.json").string();
  const WorkerReport crash = ReadWorkerReport(missing, {0, SIGSEGV});
  EXPECT_EQ(crash.kind, WorkerReport::Kind::kSummary);
  EXPECT_EQ(crash.summary["result"], kWorkerCrash);
  EXPECT_EQ(crash.summary["failure_message"], "signal 11 (SIGSEGV)");
  EXPECT_EQ(ReadWorkerReport(missing, {0, SIGABRT}).summary["failure_message"],
            "signal 6 (SIGABRT)");
  const WorkerReport stopped = ReadWorkerReport(missing, {0, SIGTERM});
  EXPECT_EQ(stopped.kind, WorkerReport::Kind::kInterrupted);
  EXPECT_EQ(stopped.message, "the worker was stopped by signal 15 (SIGTERM)");
  EXPECT_EQ(ReadWorkerReport(missing, {0, SIGKILL}).kind, WorkerReport::Kind::kInterrupted);
  const WorkerReport silent = ReadWorkerReport(missing, {1, 0});
  EXPECT_EQ(silent.summary["result"], kWorkerError);
  EXPECT_EQ(silent.summary["failure_message"], "exited with code 1 without a report");
}

TEST(WorkerReport, AnExceptionIsAFailedRowAndASetupErrorStopsTheCampaign) {
  const fs::path dir = FreshDir("errors");
  std::ofstream(dir / "e.json") << R"({"error": "NaN in the state"})";
  const WorkerReport error = ReadWorkerReport((dir / "e.json").string(), {3, 0});
  EXPECT_EQ(error.summary["result"], kWorkerError);
  EXPECT_EQ(error.summary["failure_message"], "NaN in the state");
  std::ofstream(dir / "s.json") << R"({"setup_error": "unknown node type Foo"})";
  const WorkerReport setup = ReadWorkerReport((dir / "s.json").string(), {2, 0});
  EXPECT_EQ(setup.kind, WorkerReport::Kind::kSetupError);
  EXPECT_EQ(setup.message, "unknown node type Foo");
}

/// The one-balloon fixture with a 15 s time limit: a mission that fails in seconds (the tree
/// goes home with the balloon standing, or times out).
fs::path ShortTimeoutScenario(const fs::path& dir) {
  std::string text = ReadText(std::string(TALON_TOOLS_TEST_DATA) + "/run/one_balloon.xml");
  const std::string limit = "time_limit_s=\"300\"";
  text.replace(text.find(limit), limit.size(), "time_limit_s=\"15\"");
  const fs::path path = dir / "timeout_15s.xml";
  std::ofstream(path) << text;
  return path;
}

TEST(TalonCampaign, ACrashingWorkerIsAFailedRowAndFailedRunsKeepTheirTraces) {
  // Given seed 1 that fails for lack of time and seed 2 whose worker dies of SIGSEGV (the test
  // hook).
  const fs::path dir = FreshDir("cli");
  const fs::path out = dir / "out";
  const std::string tree = std::string(TALON_TREES_DIR) + "/mbzirc_single.xml";
  setenv("TALON_CAMPAIGN_TEST_CRASH_SEED", "2", 1);
  // Under AddressSanitizer the worker's SIGSEGV would be caught, reported and turned into
  // exit 1; the worker must die of the signal, as it does outside the sanitizer build.
  const char* asan_options = std::getenv("ASAN_OPTIONS");
  const std::string saved_asan_options = asan_options != nullptr ? asan_options : "";
  const std::string crash_options =
      (saved_asan_options.empty() ? "" : saved_asan_options + ":") + "handle_segv=0";
  setenv("ASAN_OPTIONS", crash_options.c_str(), 1);
  const CommandResult run =
      Talon("campaign --tree " + tree + " --scenario " + ShortTimeoutScenario(dir).string() +
            " --seeds 1..2 -j 2 --out " + out.string());
  unsetenv("TALON_CAMPAIGN_TEST_CRASH_SEED");
  if (asan_options != nullptr) {
    setenv("ASAN_OPTIONS", saved_asan_options.c_str(), 1);
  } else {
    unsetenv("ASAN_OPTIONS");
  }

  // Then the campaign finishes with both rows, the crash one saying so.
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output,
                       "mbzirc_single.xml seed 2: worker_crash: worker process "
                       "crashed: signal 11 (SIGSEGV)"))
      << run.output;
  const std::vector<RunRow> rows = ReadRunRows((out / kRunsJsonl).string());
  ASSERT_EQ(rows.size(), 2u);
  for (const RunRow& row : rows) {
    if (row.seed == 1) {
      EXPECT_NE(row.summary.result, "success");
    } else {
      EXPECT_EQ(row.summary.result, kWorkerCrash);
    }
  }
  // The failed run keeps its trace and a viewer page; the report links both with the cause.
  EXPECT_TRUE(fs::is_regular_file(out / "traces/mbzirc_single-1.jsonl"));
  EXPECT_TRUE(fs::is_regular_file(out / "traces/mbzirc_single-1.html"));
  EXPECT_FALSE(fs::exists(out / ".work"));
  const std::string report = ReadText(out / "report.html");
  EXPECT_TRUE(Contains(report,
                       " with 1 of 1 balloons left <a "
                       "href=\"traces/mbzirc_single-1.html\">view</a>"))
      << report;
  EXPECT_TRUE(Contains(report, "worker process crashed: signal 11 (SIGSEGV) (no trace kept)"));
}

}  // namespace
}  // namespace talon::tools
