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

  // Then it passes, with the mission and wall times, and the run exits 0.
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "PASS quiet_flight (")) << run.output;
  EXPECT_TRUE(Contains(run.output, " s mission, ")) << run.output;
  EXPECT_TRUE(Contains(run.output, " s wall)\n1 passed, 0 failed\n")) << run.output;
}

TEST(TalonTest, ExpectationThatCannotHoldExitsOneNamingTheCheckAndItsLine) {
  // Given a scenario expecting every balloon popped within 5 s, on line 12.
  const std::string scenario = Data("test_verb/impossible_deadline.xml");

  const CommandResult run = Talon(WithTree(scenario));

  // Then the check fails with file:line and what was measured, and the run exits 1.
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_TRUE(Contains(run.output, "FAIL impossible_deadline: " + scenario +
                                       ":12: expected all balloons popped by 5 s: 0 of 1 popped"))
      << run.output;
  EXPECT_TRUE(Contains(run.output, "0 passed, 1 failed")) << run.output;
}

TEST(TalonTest, DirectoryRunsItsScenariosSortedAndPrintsThemInOrderWithSeveralJobs) {
  // Given a directory holding impossible_deadline.xml and quiet_flight.xml, flown two at once.
  const CommandResult run = Talon(WithTree(Data("test_verb") + " -j 2"));

  // Then both lines come in file-name order whichever mission finished first.
  EXPECT_EQ(run.exit_code, 1) << run.output;
  const std::size_t failed = run.output.find("FAIL impossible_deadline:");
  const std::size_t passed = run.output.find("PASS quiet_flight");
  ASSERT_NE(failed, std::string::npos) << run.output;
  ASSERT_NE(passed, std::string::npos) << run.output;
  EXPECT_LT(failed, passed) << run.output;
  EXPECT_TRUE(Contains(run.output, "1 passed, 1 failed")) << run.output;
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
