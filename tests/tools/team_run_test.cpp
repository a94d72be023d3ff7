// Flies a team mission through RunMission (tools/mission) and checks what only a team has:
// claims refused when two UAVs see one balloon at once, no balloon the target of two UAVs,
// per-UAV figures in the summary, one trace with a tree per UAV.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "sim/scenario_loader.hpp"
#include "tools/mission/mission_config.hpp"
#include "tools/mission/mission_run.hpp"
#include "tools/mission/mission_setup_from_scenario.hpp"

namespace talon::tools {
namespace {

const std::string kSource = TALON_SOURCE_DIR;

TEST(TeamRun, TwoUavsSeeingOneBalloonLeaveItToOneAndTheSummaryHasTheTeamFigures) {
  // The balloon on the border between two strips is in view of two UAVs at once: the first
  // to claim it takes it; the other sees the claim in the manager's state and leaves it (or,
  // had both claimed within a message's latency, would have been refused).
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "talon_team_run_test";
  std::filesystem::create_directories(dir);
  MissionRunRequest request;
  request.tree_path = kSource + "/trees/mbzirc_team.xml";
  request.scenario_path = kSource + "/tests/scenarios/team/team_same_balloon.xml";
  request.trace_path = (dir / "trace.jsonl").string();
  request.summary_path = (dir / "summary.json").string();
  request.mission =
      LoadMissionConfig(kSource + "/tests/scenarios/team/team_same_balloon.mission.json");
  const MissionSummary summary = RunMission(request);

  EXPECT_EQ(summary.result, "success") << summary.OneLine();
  EXPECT_EQ(summary.uav_count, 3);
  EXPECT_EQ(summary.claim_conflicts, 0);
  // Each balloon was some UAV's target, and one UAV's only (a UAV may approach its own
  // target more than once: the upwind guard sends it round in this scenario's 3 m/s wind).
  std::map<int, std::set<int>> targeted_by;  // true balloon -> UAVs whose target it was
  std::ifstream world_trace(request.trace_path);
  for (std::string line; std::getline(world_trace, line);) {
    const nlohmann::json record = nlohmann::json::parse(line);
    if (record.at("type") != "world") continue;
    for (const nlohmann::json& target : record.at("targets")) {
      const int uav = target.at("uav");
      for (const nlohmann::json& belief : record.at("beliefs")) {
        if (belief.at("uav") != uav || belief.at("id") != target.at("id")) continue;
        const auto p_belief = belief.at("p").get<std::vector<double>>();
        int nearest = -1;
        double nearest_m = 3.0;  // the balloons stand 8 m or more apart
        for (const nlohmann::json& balloon : record.at("balloons")) {
          const auto p_true = balloon.at("p").get<std::vector<double>>();
          const double distance_m = std::hypot(p_true[0] - p_belief[0], p_true[1] - p_belief[1]);
          if (distance_m < nearest_m) {
            nearest_m = distance_m;
            nearest = balloon.at("id");
          }
        }
        if (nearest >= 0) targeted_by[nearest].insert(uav);
      }
    }
  }
  EXPECT_EQ(targeted_by.size(), static_cast<std::size_t>(summary.balloons_total));
  for (const auto& [balloon, uavs] : targeted_by)
    EXPECT_EQ(uavs.size(), 1u) << "balloon " << balloon << " was the target of several UAVs";
  EXPECT_GE(summary.min_separation_m, 3.0);
  int popped_by_uavs = 0;
  for (const UavSummary& uav : summary.uavs)
    popped_by_uavs += uav.balloons_popped;
  EXPECT_EQ(popped_by_uavs, summary.balloons_popped);
  EXPECT_GT(summary.messages_sent, 0);

  std::ifstream summary_file(request.summary_path);
  const nlohmann::json json = nlohmann::json::parse(summary_file);
  EXPECT_EQ(json.at("uavs").size(), 3u);
  EXPECT_TRUE(json.contains("min_separation_m"));
  EXPECT_TRUE(json.contains("claim_conflicts"));
  EXPECT_TRUE(json.contains("handovers"));

  // One header and ticks per UAV, each stamped with its uav.
  std::set<int> headers;
  std::set<int> ticking;
  std::ifstream trace(request.trace_path);
  for (std::string line; std::getline(trace, line);) {
    const nlohmann::json record = nlohmann::json::parse(line);
    const std::string type = record.at("type");
    if (type == "header") {
      headers.insert(record.at("uav").get<int>());
      // Every value flown is in the header, the task manager's too.
      EXPECT_DOUBLE_EQ(
          record.at("run").at("mission").at("task_manager").at("claim_radius_m").get<double>(),
          8.0);
    }
    if (type == "tick") ticking.insert(record.at("uav").get<int>());
  }
  EXPECT_EQ(headers, (std::set<int>{0, 1, 2}));
  EXPECT_EQ(ticking, (std::set<int>{0, 1, 2}));
}

TEST(TeamRun, TheTaskManagerSectionReachesTheManagerAndTheTraceHeader) {
  const sim::Scenario scenario =
      sim::LoadScenario(kSource + "/sim/scenarios/mbzirc2020_team.xml", 1);
  const nodes::MissionSetup setup = MissionSetupFor(scenario, 0, 5);
  const MissionConfig config =
      ParseMissionConfig(R"({"task_manager": {"claim_radius_m": 6.5}})", "m.json");
  EXPECT_DOUBLE_EQ(config.runtime.task_manager.claim_radius_m, 6.5);
  EXPECT_DOUBLE_EQ(
      TaskManagerFor(scenario, setup, config.runtime.task_manager).State(0.0).claim_radius_m, 6.5);
  EXPECT_DOUBLE_EQ(TaskManagerFor(scenario, setup).State(0.0).claim_radius_m, 8.0);
}

TEST(TeamRun, AOneUavSummaryCarriesNoTeamFields) {
  MissionSummary summary;
  const nlohmann::json json = summary.ToJson();
  EXPECT_FALSE(json.contains("uavs"));
  EXPECT_FALSE(json.contains("min_separation_m"));
}

}  // namespace
}  // namespace talon::tools
