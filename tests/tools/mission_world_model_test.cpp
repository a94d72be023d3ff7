// The mission configuration's world_model, runtime and pole_clearance reach the UAV and the trace
// (tools/mission/mission_run.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "sim/scenario_loader.hpp"
#include "tools/mission/mission_run.hpp"

namespace talon::tools {
namespace {

const std::string kSource = TALON_SOURCE_DIR;

sim::Scenario ShortDefaultScenario() {
  sim::Scenario scenario = sim::LoadScenario(kSource + "/sim/scenarios/mbzirc2020.xml", 1);
  scenario.time_limit_s = 1.0;
  return scenario;
}

TEST(MissionWorldModel, TheTraceHeaderRecordsTheWorldModelTheMissionWasGiven) {
  const std::filesystem::path trace =
      std::filesystem::temp_directory_path() / "talon_mission_world_model_test.jsonl";
  MissionRunRequest request;
  request.tree_path = kSource + "/trees/mbzirc_single.xml";
  request.trace_path = trace.string();
  request.mission.world_model.parallax_refute_ratio = 2.2;
  request.mission.world_model.refuted_after = 6;
  RunMission(request, ShortDefaultScenario());

  std::ifstream in(trace);
  std::string first_line;
  ASSERT_TRUE(std::getline(in, first_line));
  const nlohmann::json header = nlohmann::json::parse(first_line);
  const nlohmann::json& world_model = header.at("run").at("mission").at("world_model");
  EXPECT_DOUBLE_EQ(world_model.at("parallax_refute_ratio").get<double>(), 2.2);
  EXPECT_EQ(world_model.at("refuted_after").get<int>(), 6);
  EXPECT_DOUBLE_EQ(world_model.at("gate_m").get<double>(), nodes::WorldModel::Params{}.gate_m);
}

TEST(MissionWorldModel, TheMissionsWorldModelIsTheOneTheUavBuilds) {
  // A world model the WorldModel itself refuses (the file parser would have refused it first)
  // fails the run before take-off: the mission's parameters, not the defaults, were used.
  MissionRunRequest request;
  request.tree_path = kSource + "/trees/mbzirc_single.xml";
  request.mission.world_model.gate_m = -1.0;
  EXPECT_THROW(RunMission(request, ShortDefaultScenario()), std::invalid_argument);
}

TEST(MissionWorldModel, TheTraceHeaderRecordsTheRuntimePoleClearanceAndPerceptionFlown) {
  const std::filesystem::path trace =
      std::filesystem::temp_directory_path() / "talon_mission_runtime_test.jsonl";
  MissionRunRequest request;
  request.tree_path = kSource + "/trees/mbzirc_single.xml";
  request.trace_path = trace.string();
  request.mission.runtime.max_pole_lean_m = 3.0;
  request.mission.runtime.tick_period_s = 0.1;
  request.mission.runtime.poles.clearance_m = 2.5;
  request.mission.runtime.perception.tracker.min_hits = 2;
  request.mission.runtime.perception.localiser.diameter_m = 0.5;
  const MissionSummary summary = RunMission(request, ShortDefaultScenario());

  std::ifstream in(trace);
  std::string first_line;
  ASSERT_TRUE(std::getline(in, first_line));
  const nlohmann::json mission = nlohmann::json::parse(first_line).at("run").at("mission");
  EXPECT_DOUBLE_EQ(mission.at("runtime").at("max_pole_lean_m").get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(mission.at("runtime").at("tick_period_s").get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(mission.at("pole_clearance").at("clearance_m").get<double>(), 2.5);
  EXPECT_EQ(mission.at("runtime").at("kept_depth_images").get<int>(), 4);
  EXPECT_EQ(mission.at("perception").at("tracker").at("min_hits").get<int>(), 2);
  EXPECT_DOUBLE_EQ(mission.at("perception").at("localiser").at("diameter_m").get<double>(), 0.5);
  // The tick period flown is the one given: a second of mission at 10 Hz, not 20.
  std::int64_t ticks = 0;
  for (std::string line; std::getline(in, line);) {
    if (nlohmann::json::parse(line).contains("tick")) ++ticks;
  }
  EXPECT_GE(ticks, 9);
  EXPECT_LE(ticks, 11);
}

TEST(MissionWorldModel, ARuntimeTheLoopRefusesFailsTheRunBeforeTakeOff) {
  MissionRunRequest request;
  request.tree_path = kSource + "/trees/mbzirc_single.xml";
  request.mission.runtime.kept_depth_images = 0;
  EXPECT_THROW(RunMission(request, ShortDefaultScenario()), std::invalid_argument);
}

}  // namespace
}  // namespace talon::tools
