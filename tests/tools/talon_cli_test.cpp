// Runs the `talon` executable as a user would and checks its output and exit codes.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "talon_runner.hpp"

namespace {

using talon::tools::test::CommandResult;
using talon::tools::test::Talon;

std::string Data(const std::string& name) {
  return std::string(TALON_TOOLS_TEST_DATA) + "/" + name;
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("talon_cli_test_" + name)).string();
}

TEST(TalonCheck, AcceptsEveryShippedTree) {
  const CommandResult run = Talon("check " + std::string(TALON_TREES_DIR) + "/*.xml");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("valid"), std::string::npos);
}

TEST(TalonCheck, ReportsEachProblemAsFileLineColumnAndExitsOne) {
  const CommandResult run = Talon("check " + Data("typo_tree.xml"));
  EXPECT_EQ(run.exit_code, 1);
  // The unknown type at line 4, column 7, with the nearest valid name.
  EXPECT_NE(run.output.find("typo_tree.xml:4:7: error: unknown node type 'AlwaysSucess'; did you "
                            "mean 'AlwaysSuccess'?"),
            std::string::npos)
      << run.output;
  // The script error points inside the script, at the end where an operand is missing.
  EXPECT_NE(run.output.find("typo_tree.xml:5:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("script syntax error"), std::string::npos) << run.output;
}

TEST(TalonCheck, ReportsLiteralsOutsideTheirPortsConstraintButNotBlackboardReferences) {
  // Given a tree with two literals the leaves' ports refuse and a timeout from the blackboard,
  const CommandResult run = Talon("check " + Data("out_of_range_tree.xml"));
  // then check names both literals, with file:line:col, node, port, value and constraint,
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("out_of_range_tree.xml:4:53: error: port 'speed_m_s' of ChangeCourse "
                            "'toward' must be > 0, got -2"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("out_of_range_tree.xml:5:52: error: port 'tolerance_deg' of "
                            "AlignToTarget 'face' must be >= 0, got -5"),
            std::string::npos)
      << run.output;
  // and leaves the reference alone: its value is checked when the leaf reads it.
  EXPECT_EQ(run.output.find("timeout_s"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("2 problems"), std::string::npos) << run.output;
}

TEST(TalonCheck, ReportsPortsThatDisagreeOnABlackboardKeysTypeNamingBoth) {
  // Given a tree whose leaf reads the balloon id SelectTarget writes (an int) as a range,
  const std::string tree = Data("key_type_clash_tree.xml");
  const CommandResult run = Talon("check " + tree);
  // then check fails at the reading port, naming the writing port and where it is.
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find(tree +
                            ":5:53: error: blackboard key 'target' is a double here "
                            "(toward: ChangeCourse.range_m), but " +
                            tree + ":4:36 writes it as int (nearest: SelectTarget.target)"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("1 problem"), std::string::npos) << run.output;
}

TEST(TalonCheck, UsesAPaletteForNodeTypesOfOtherPlugins) {
  EXPECT_EQ(Talon("check " + Data("plugin_tree.xml")).exit_code, 1);
  const CommandResult run =
      Talon("check " + Data("plugin_tree.xml") + " --palette " + Data("gripper_palette.xml"));
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST(TalonVerbs, SeveralTreesAndNoMainTreeIsAnErrorForEveryVerbThatRunsTheFile) {
  // Given a file of two trees that does not say which one runs,
  const std::string library = Data("subtree_library.xml");
  const std::string out = TempPath("several_trees_campaign");
  struct Verb {
    std::string arguments;
    int exit_code;
  };
  const std::vector<Verb> verbs = {
      {"check " + library, 1},
      {"dry-run " + library + " --ticks 1", 1},
      {"run --tree " + library + " --scenario " + Data("run/one_balloon.xml"), 2},
      {"test " + Data("test_verb/quiet_flight.xml") + " --tree " + library, 2},
      {"campaign --tree " + library + " --scenario " + Data("run/one_balloon.xml") +
           " --seeds 1..1 --out " + out,
       2},
  };
  for (const Verb& verb : verbs) {
    // when a verb would run it, then it refuses before ticking, naming the trees, at <root>.
    const CommandResult run = Talon(verb.arguments);
    EXPECT_EQ(run.exit_code, verb.exit_code) << verb.arguments << "\n" << run.output;
    EXPECT_NE(run.output.find("subtree_library.xml:1:1: error: several trees (Hover, Climb) and "
                              "no main tree; add main_tree_to_execute"),
              std::string::npos)
        << verb.arguments << "\n"
        << run.output;
    EXPECT_EQ(run.output.find("PASS"), std::string::npos) << run.output;
  }
}

TEST(TalonCheck, ALibraryOfSubtreesIsCheckedThroughAFileThatIncludesIt) {
  const CommandResult run = Talon("check " + Data("uses_subtree_library.xml"));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("1 file valid"), std::string::npos) << run.output;
}

TEST(TalonCheck, SaysWhenAFileCannotBeRead) {
  const CommandResult run = Talon("check " + Data("no_such_tree.xml"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("no_such_tree.xml: error: cannot open the file"), std::string::npos)
      << run.output;
}

TEST(TalonDryRun, PrintsTheTreeWithStatusMarksAfterEachTick) {
  const CommandResult run = Talon("dry-run " + std::string(TALON_TREES_DIR) +
                                  "/mbzirc_single.xml --ticks 3 --stub BalloonInView=FAILURE");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("tick 3"), std::string::npos);
  EXPECT_NE(run.output.find("[*] Sequence 'mission'"), std::string::npos) << run.output;
  // A dry run scripts the mission leaves: the take-off stub succeeds at once.
  EXPECT_NE(run.output.find("[✓] TakeOff 'take_off'"), std::string::npos) << run.output;
}

TEST(TalonDryRun, WritesATraceAndAConformanceTickLog) {
  const std::string trace = TempPath("trace.jsonl");
  const std::string ticks = TempPath("ticks.jsonl");
  const CommandResult run = Talon("dry-run " + std::string(TALON_TREES_DIR) +
                                  "/mbzirc_single.xml --ticks 5 --quiet --trace " + trace +
                                  " --tick-log " + ticks + " --bb target");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream trace_file(trace);
  std::string line;
  ASSERT_TRUE(std::getline(trace_file, line));
  const nlohmann::json header = nlohmann::json::parse(line);
  EXPECT_EQ(header["format"], "talon-trace");
  EXPECT_EQ(header["version"], 1);
  EXPECT_EQ(header["nodes"][0]["uid"], 1);
  int tick_lines = 0;
  while (std::getline(trace_file, line))
    tick_lines += nlohmann::json::parse(line)["type"] == "tick";
  EXPECT_EQ(tick_lines, 5);
  std::ifstream ticks_file(ticks);
  ASSERT_TRUE(std::getline(ticks_file, line));
  const nlohmann::json first = nlohmann::json::parse(line);
  EXPECT_EQ(first["tick"], 1);
  EXPECT_TRUE(first["bb"].contains("target"));
}

TEST(TalonDryRun, RejectsABadStubAndAnUnwritableOutput) {
  EXPECT_EQ(
      Talon("dry-run " + std::string(TALON_TREES_DIR) + "/mbzirc_single.xml --stub Bad").exit_code,
      2);
  const CommandResult run = Talon("dry-run " + std::string(TALON_TREES_DIR) +
                                  "/mbzirc_single.xml --trace /nonexistent/dir/trace.jsonl");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("cannot write the trace"), std::string::npos) << run.output;
}

TEST(TalonNodes, ListsPortsAndWritesAPaletteThatLoadsBack) {
  const CommandResult list = Talon("nodes RetryUntilSuccessful");
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_NE(list.output.find("in num_attempts: int"), std::string::npos) << list.output;
  // A constrained port shows its constraint.
  const CommandResult leaf = Talon("nodes ChangeCourse");
  EXPECT_NE(leaf.output.find("in speed_m_s: double = \"2.0\" [> 0] - cruise speed"),
            std::string::npos)
      << leaf.output;
  const std::string palette = TempPath("palette.xml");
  ASSERT_EQ(Talon("nodes --include-builtins --palette " + palette).exit_code, 0);
  std::ifstream file(palette);
  std::stringstream text;
  text << file.rdbuf();
  EXPECT_NE(text.str().find("<Decorator ID=\"RetryUntilSuccessful\">"), std::string::npos);
  EXPECT_NE(text.str().find("<Metadata constraint_speed_m_s=\"&gt; 0\"/>"), std::string::npos);
  EXPECT_EQ(Talon("check " + Data("plugin_tree.xml") + " --palette " + palette).exit_code, 1);
}

TEST(TalonNodes, SuggestsTheNearestTypeForATypo) {
  const CommandResult run = Talon("nodes Sequense");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("did you mean 'Sequence'?"), std::string::npos) << run.output;
}

// Found by tests/fuzz/image_fuzz: a 57-byte BMP whose header declares 2^21 pixels across made
// OpenCV assert, and `talon detect` exited 1 with the assertion instead of 2 with the file.
TEST(TalonDetect, AnImageWhoseHeaderOpenCvRefusesIsBadInput) {
  const std::string image =
      std::string(TALON_FUZZ_CORPUS) + "/image_fuzz/regression_wide_header.bmp";
  const CommandResult run = Talon("detect " + image);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("talon detect: cannot read image '" + image +
                            "': its header declares a size OpenCV refuses"),
            std::string::npos)
      << run.output;
}

}  // namespace
