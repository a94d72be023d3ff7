// `talon run` as a user runs it: a whole (short) mission, its summary and trace, and every
// kind of bad input stopping before take-off.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "talon_runner.hpp"

namespace talon::tools::test {
namespace {

const std::string kData = std::string(TALON_TOOLS_TEST_DATA) + "/run/";
const std::string kDefaultTree = std::string(TALON_TREES_DIR) + "/mbzirc_single.xml";

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "talon_run_test_" + name;
}

TEST(TalonRun, FliesAShortMissionAndWritesSummaryAndTrace) {
  const std::string summary_path = TempPath("summary.json");
  const std::string trace_path = TempPath("trace.jsonl");
  const CommandResult run =
      Talon("run --tree " + kDefaultTree + " --scenario " + kData + "one_balloon.xml --summary " +
            summary_path + " --trace " + trace_path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("success: 1/1 balloons popped"), std::string::npos) << run.output;

  std::ifstream summary_file(summary_path);
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  EXPECT_EQ(summary["result"], "success");
  EXPECT_EQ(summary["balloons_total"], 1);
  EXPECT_EQ(summary["balloons_popped"], 1);
  EXPECT_EQ(summary["crashes"], 0);
  EXPECT_EQ(summary["geofence_violations"], 0);
  EXPECT_GE(summary["attempts"].get<int>(), 1);
  EXPECT_EQ(summary["false_approaches"], 0);
  EXPECT_EQ(summary["tree_status"], "SUCCESS");  // went home and landed
  EXPECT_GT(summary["last_pop_time_s"].get<double>(), 0.0);
  EXPECT_GT(summary["mission_time_s"].get<double>(), summary["last_pop_time_s"].get<double>());
  for (const char* field : {"geofence_interventions", "wall_time_s", "real_time_factor"}) {
    EXPECT_TRUE(summary.contains(field)) << field;
  }

  std::ifstream trace_file(trace_path);
  std::string line;
  ASSERT_TRUE(std::getline(trace_file, line));
  const nlohmann::json header = nlohmann::json::parse(line);
  EXPECT_EQ(header["type"], "header");
  EXPECT_EQ(header["run"]["scenario"], "one_balloon");
  int ticks = 0, worlds = 0, pops = 0;
  while (std::getline(trace_file, line)) {
    const nlohmann::json record = nlohmann::json::parse(line);
    ticks += record["type"] == "tick";
    worlds += record["type"] == "world";
    pops += record["type"] == "event" && record["kind"] == "pop";
  }
  // 20 Hz ticks and 5 Hz snapshots over the whole mission.
  const double mission_s = summary["mission_time_s"].get<double>();
  EXPECT_NEAR(ticks, 20.0 * mission_s, 3.0);
  EXPECT_NEAR(worlds, 5.0 * mission_s, 3.0);
  EXPECT_EQ(pops, 1);
}

TEST(TalonRun, ALeafFaultEndsTheMissionAsTreeFailureNamingTheNode) {
  const std::string summary_path = TempPath("fault_summary.json");
  const CommandResult run = Talon("run --tree " + kData + "bad_leaf_altitude.xml --scenario " +
                                  kData + "one_balloon.xml --summary " + summary_path);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  std::ifstream summary_file(summary_path);
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  EXPECT_EQ(summary["result"], "tree_failure");
  EXPECT_EQ(summary["failed_node"], "take_off");
  EXPECT_NE(summary["failure_message"].get<std::string>().find("geofence"), std::string::npos);
}

TEST(TalonRun, BadInputStopsBeforeTakeOffWithExitTwo) {
  const CommandResult unknown_leaf =
      Talon("run --tree " + kData + "unknown_leaf.xml --scenario " + kData + "one_balloon.xml");
  EXPECT_EQ(unknown_leaf.exit_code, 2);
  EXPECT_NE(
      unknown_leaf.output.find("unknown_leaf.xml:7:7: error: unknown node type 'DropPayload'"),
      std::string::npos)
      << unknown_leaf.output;

  const CommandResult bad_scenario =
      Talon("run --tree " + kDefaultTree + " --scenario " + kData + "bad_scenario.xml");
  EXPECT_EQ(bad_scenario.exit_code, 2);
  EXPECT_NE(bad_scenario.output.find("bad_scenario.xml:5:"), std::string::npos)
      << bad_scenario.output;

  const CommandResult unwritable = Talon("run --tree " + kDefaultTree + " --scenario " + kData +
                                         "one_balloon.xml --trace /nonexistent/dir/t.jsonl");
  EXPECT_EQ(unwritable.exit_code, 2);
  EXPECT_NE(unwritable.output.find("cannot write the trace"), std::string::npos)
      << unwritable.output;
  EXPECT_EQ(unwritable.output.find("balloons popped"), std::string::npos)
      << "nothing may fly: " << unwritable.output;

  const CommandResult missing = Talon("run --tree " + kDefaultTree + " --scenario nope.xml");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("nope.xml"), std::string::npos) << missing.output;
}

}  // namespace
}  // namespace talon::tools::test
