// Runs `talon test` as a user would (tools/talon/test_verb.cpp) on small fixture scenarios
// under data/test_verb/: 20 s scenarios, so each test takes well under a second.
#include <gtest/gtest.h>

#include <string>

#include "talon_runner.hpp"
#include "test_files.hpp"

namespace {

using talon::tools::test::Contains;

using talon::tools::test::CommandResult;
using talon::tools::test::Talon;

std::string Data(const std::string& name) {
  return std::string(TALON_TOOLS_TEST_DATA) + "/" + name;
}

// The tests run in tests/tools, where the default tree path does not resolve.
std::string WithTree(const std::string& arguments) {
  return "test " + arguments + " --tree " + std::string(TALON_TREES_DIR) + "/mbzirc_single.xml";
}

TEST(TalonTest, PassingScenarioExitsZeroWithItsPassLineAndTheTally) {
  // Given a 20 s calm flight that expects no crash and no geofence violation.
  const CommandResult run = Talon(WithTree(Data("test_verb/quiet_flight.xml")));

  // Then it passes, flown on the scenario's own seed, with a line for that run; exit 0.
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "PASS quiet_flight (1 seed, ")) << run.output;
  EXPECT_TRUE(Contains(run.output, " s wall)\n  seed 7: ")) << run.output;
  EXPECT_TRUE(Contains(run.output, "\n1 passed, 0 failed\n")) << run.output;
}

TEST(TalonTest, ExpectationThatCannotHoldExitsOneNamingTheCheckAndItsLine) {
  // Given a scenario expecting every balloon popped within 5 s, on line 12.
  const std::string scenario = Data("test_verb/impossible_deadline.xml");

  const CommandResult run = Talon(WithTree(scenario));

  // Then the check fails with file:line and what was measured, and the run exits 1.
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_TRUE(Contains(run.output, "FAIL impossible_deadline (1 seed, ")) << run.output;
  EXPECT_TRUE(Contains(run.output, scenario +
                                       ":12: 0 of 1 runs met this <expect>, 1 needed (1); "
                                       "seed 7: " +
                                       scenario +
                                       ":12: expected all balloons popped by 5 s: 0 of 1 popped"))
      << run.output;
  EXPECT_TRUE(Contains(run.output, "0 passed, 1 failed")) << run.output;
}

TEST(TalonTest, DirectoryRunsItsScenariosSortedAndPrintsThemInOrderWithSeveralJobs) {
  // Given a directory holding impossible_deadline.xml and quiet_flight.xml, flown two at once.
  const CommandResult run = Talon(WithTree(Data("test_verb") + " -j 2"));

  // Then both lines come in file-name order whichever mission finished first.
  EXPECT_EQ(run.exit_code, 1) << run.output;
  const std::size_t failed = run.output.find("FAIL impossible_deadline (");
  const std::size_t passed = run.output.find("PASS quiet_flight");
  ASSERT_NE(failed, std::string::npos) << run.output;
  ASSERT_NE(passed, std::string::npos) << run.output;
  EXPECT_LT(failed, passed) << run.output;
  EXPECT_TRUE(Contains(run.output, "1 passed, 1 failed")) << run.output;
}

TEST(TalonTest, ASeedSetIsFlownSeedBySeedAndJudgedByItsSuccessRate) {
  // Given 20 s flights over seeds 1..5: every run meets "no crash" (rate 0.6 needed), and no
  // run can pop its balloon within 5 s (rate 0.8 needed: 4 of 5).
  const std::string scenario = Data("seed_sets/seed_set.xml");

  const CommandResult run = Talon(WithTree(scenario + " -j 2"));

  // Then the five runs have a line each, in seed order, the second element fails with its
  // tally and a failing seed's reason, and the run exits 1.
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_TRUE(Contains(run.output, "FAIL seed_set (5 seeds, ")) << run.output;
  std::size_t last = 0;
  for (int seed = 1; seed <= 5; ++seed) {
    const std::size_t at = run.output.find("\n  seed " + std::to_string(seed) + ": ");
    ASSERT_NE(at, std::string::npos) << seed << run.output;
    EXPECT_GT(at, last) << seed << run.output;
    last = at;
  }
  EXPECT_FALSE(Contains(run.output, ":13: ")) << "the no-crash element holds" << run.output;
  EXPECT_TRUE(Contains(run.output, scenario + ":14: 0 of 5 runs met this <expect>, 4 needed (0.8); "
                                              "seed 1: "))
      << run.output;
  EXPECT_TRUE(Contains(run.output, "0 passed, 1 failed")) << run.output;
}

TEST(TalonTest, SeedFliesOnlyThatSeedForEveryElement) {
  const CommandResult run = Talon(WithTree(Data("seed_sets/seed_set.xml") + " --seed 3"));

  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_TRUE(Contains(run.output, "FAIL seed_set (1 seed, ")) << run.output;
  EXPECT_TRUE(Contains(run.output, "\n  seed 3: ")) << run.output;
  EXPECT_FALSE(Contains(run.output, "\n  seed 1: ")) << run.output;
}

TEST(TalonTest, ARateOverFewerThanFiveSeedsIsBadInput) {
  const std::string scenario = Data("seed_sets/rate_over_two_seeds.xml");

  const CommandResult run = Talon(WithTree(scenario));

  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Contains(run.output, scenario + ":12: min_success_rate needs seeds=")) << run.output;
}

TEST(TalonTest, ABadMissionConfigurationIsBadInputNamingTheFile) {
  const std::string mission = Data("seed_sets/bad_mission.json");

  const CommandResult run =
      Talon(WithTree(Data("test_verb/quiet_flight.xml") + " --mission " + mission));

  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Contains(
      run.output,
      mission +
          ": unknown key 'balloon_colors'; expected "
          "balloon_colours, balloon_count, world_model, runtime, pole_clearance, team, separation, "
          "task_manager, detector, tracker, box_filter or localiser; "
          "did you mean 'balloon_colours'?"))
      << run.output;
}

TEST(TalonTest, ScenarioWithoutExpectationsIsBadInputAndExitsTwo) {
  const std::string scenario = Data("test_verb_no_expect.xml");

  const CommandResult run = Talon(WithTree(scenario));

  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Contains(run.output, scenario + ": has no <expect>: nothing to test")) << run.output;
  EXPECT_FALSE(Contains(run.output, "passed")) << run.output;
}

TEST(TalonTest, MissingScenarioFileIsBadInputAndExitsTwo) {
  const std::string missing = Data("test_verb/no_such_scenario.xml");

  const CommandResult run = Talon(WithTree(missing));

  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Contains(run.output, missing + ": no such scenario file or directory")) << run.output;
}

TEST(TalonTest, MissingTreeIsBadInputAndExitsTwoBeforeAnyFlight) {
  // Given no --tree, from tests/tools where trees/mbzirc_single.xml does not exist.
  const CommandResult run = Talon("test " + Data("test_verb/quiet_flight.xml"));

  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Contains(run.output, "no tree file 'trees/mbzirc_single.xml'")) << run.output;
  EXPECT_FALSE(Contains(run.output, "PASS")) << run.output;
}

}  // namespace
