#include "tools/campaign/campaign_worker.hpp"

#include <sys/prctl.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/scenario_error.hpp"
#include "sim/scenario_loader.hpp"
#include "tools/campaign/run_cause.hpp"
#include "tools/mission/detector_choice.hpp"
#include "tools/mission/mission_config.hpp"
#include "tools/mission/mission_run.hpp"

namespace talon::tools {
namespace {

void WriteReport(const std::string& path, const nlohmann::json& report) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << report.dump() << '\n';
  }
  std::filesystem::rename(temporary, path);
}

bool IsInterruption(int signal) {
  return signal == SIGINT || signal == SIGTERM || signal == SIGHUP || signal == SIGQUIT ||
         signal == SIGKILL;
}

std::string SignalName(int signal) {
  const char* abbreviation = sigabbrev_np(signal);
  return "signal " + std::to_string(signal) +
         (abbreviation != nullptr ? " (SIG" + std::string(abbreviation) + ")" : std::string());
}

nlohmann::json WorkerFailure(const char* result, const std::string& message) {
  MissionSummary summary;
  summary.result = result;
  summary.failure_message = message;
  return summary.ToJson();
}

}  // namespace

int RunWorker(const WorkerRequest& request) {
  // A worker would outlive a campaign killed from outside (GNU parallel's SIGTERM reaches the
  // campaign only) unless the kernel ends it with its parent.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (const char* crash_seed = std::getenv("TALON_CAMPAIGN_TEST_CRASH_SEED")) {
    if (std::to_string(request.seed) == crash_seed) std::raise(SIGSEGV);
  }
  MissionRunRequest mission;
  mission.tree_path = request.tree;
  mission.scenario_path = request.scenario;
  mission.seed = request.seed;
  mission.trace_path = request.trace_path;
  try {
    sim::Scenario scenario;
    try {
      scenario = sim::LoadScenario(request.scenario, request.seed);
    } catch (const sim::ScenarioError& error) {
      throw MissionSetupError(error.what());
    }
    try {
      if (!request.mission.empty()) mission.mission = LoadMissionConfig(request.mission);
      ParseDetectorChoice(request.detector).ApplyTo(mission.mission.runtime.perception);
    } catch (const std::invalid_argument& error) {
      throw MissionSetupError(error.what());
    }
    const MissionSummary summary = RunMission(mission, scenario);
    WriteReport(request.result_path, {{"summary", summary.ToJson()}});
    return 0;
  } catch (const MissionSetupError& error) {
    WriteReport(request.result_path, {{"setup_error", error.what()}});
    return 2;
  } catch (const std::exception& error) {
    WriteReport(request.result_path, {{"error", error.what()}});
    return 3;
  }
}

WorkerReport ReadWorkerReport(const std::string& result_path, const WorkerExit& exit) {
  WorkerReport report;
  if (exit.signal != 0) {
    if (IsInterruption(exit.signal)) {
      report.kind = WorkerReport::Kind::kInterrupted;
      report.message = "the worker was stopped by " + SignalName(exit.signal);
    } else {
      report.summary = WorkerFailure(kWorkerCrash, SignalName(exit.signal));
    }
    return report;
  }
  nlohmann::json json;
  {
    std::ifstream in(result_path);
    if (in) json = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  }
  if (!json.is_object()) {
    report.summary = WorkerFailure(
        kWorkerError, "exited with code " + std::to_string(exit.exit_code) + " without a report");
    return report;
  }
  if (json.contains("setup_error")) {
    report.kind = WorkerReport::Kind::kSetupError;
    report.message = json["setup_error"].is_string() ? json["setup_error"].get<std::string>()
                                                     : json["setup_error"].dump();
    return report;
  }
  if (json.contains("error")) {
    report.summary =
        WorkerFailure(kWorkerError, json["error"].is_string() ? json["error"].get<std::string>()
                                                              : json["error"].dump());
    return report;
  }
  if (!json.contains("summary") || !json["summary"].is_object()) {
    report.summary = WorkerFailure(kWorkerError, "its report has no summary: " + json.dump());
    return report;
  }
  report.summary = json["summary"];
  return report;
}

}  // namespace talon::tools
