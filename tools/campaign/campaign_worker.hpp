#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace talon::tools {

/// One mission for a worker process: the campaign flies every run in a child process of its
/// own (ForkChild), so a mission that crashes (a broken invariant, a segfault) costs that run
/// only, and each child reports through a file, not shared memory.
struct WorkerRequest {
  std::string tree;
  std::string scenario;
  std::string mission;              ///< Mission configuration file; empty: the defaults.
  std::string detector = "colour";  ///< --detector: "colour" or "dnn:MODEL.onnx".
  std::uint64_t seed = 0;
  std::string result_path;  ///< The worker's report, JSON: {"summary": ...} or {"error": ...}.
  std::string trace_path;   ///< Where the worker writes the mission's trace; empty: none.
};

/// The child's side: flies the request and writes its report (to a temporary file renamed
/// into place, so a half-written report is never read). Returns the exit code: 0 flown,
/// 2 bad input before take-off (MissionSetupError), 3 the mission stopped on an exception.
/// Test hook: when TALON_CAMPAIGN_TEST_CRASH_SEED equals the seed, the worker raises SIGSEGV
/// before flying, so the tests can show that a crashing child becomes a failed row.
int RunWorker(const WorkerRequest& request);

/// How a worker process ended (from waitpid): its exit code, or the signal that killed it.
struct WorkerExit {
  int exit_code = 0;
  int signal = 0;  ///< Non-zero: killed by this signal.
};

/// What the campaign makes of a finished worker.
struct WorkerReport {
  enum class Kind {
    kSummary,      ///< A row: the mission's summary, or kWorkerCrash / kWorkerError.
    kSetupError,   ///< The input does not fly at all (the tree does not load): stop.
    kInterrupted,  ///< Killed from outside (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGKILL): no row,
                   ///< a rerun flies it again.
  };
  Kind kind = Kind::kSummary;
  /// kSummary: the summary's JSON (MissionSummary::ToJson), which with the run's key, tree,
  /// scenario, seed and version makes its row (RunRowFromJson).
  nlohmann::json summary;
  std::string message;  ///< kSetupError, kInterrupted: what happened.
};

/// Reads the report a worker left at `result_path` and how it ended. A worker killed by a
/// signal other than an interruption becomes a kWorkerCrash summary (run_cause.hpp) ("signal 11
/// (SIGSEGV)"); one that reported an exception, or exited without a report, a kWorkerError summary.
WorkerReport ReadWorkerReport(const std::string& result_path, const WorkerExit& exit);

}  // namespace talon::tools
