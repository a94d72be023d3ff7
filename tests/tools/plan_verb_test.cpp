// Runs `talon plan --scenario` as a user would (tools/talon/plan_verb.cpp) and checks its
// figures, its SVG and its errors for scenario files that cannot be loaded.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "talon_runner.hpp"
#include "test_files.hpp"

namespace {

using talon::tools::test::Contains;

using talon::tools::test::CommandResult;
using talon::tools::test::Talon;

// The repository's default scenario, sim/scenarios/mbzirc2020.xml.
std::string DefaultScenario() {
  return (std::filesystem::path(TALON_TOOLS_TEST_DATA) / ".." / ".." / ".." / "sim" / "scenarios" /
          "mbzirc2020.xml")
      .lexically_normal()
      .string();
}

// A fresh directory of this test's own under the system's temporary directory.
std::filesystem::path TempDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("talon_plan_verb_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(TalonPlanScenario, PrintsPathLengthAndFullCoverageOfTheDefaultScenario) {
  // Given the repository's MBZIRC 2020 scenario (100 x 40 x 20 m arena, 640x480 at 90 deg).
  const std::string scenario = DefaultScenario();
  ASSERT_TRUE(std::filesystem::exists(scenario)) << scenario;

  // When planning from it.
  const CommandResult run = Talon("plan --scenario " + scenario);

  // Then it names the scenario, plans the 90 x 30 m search area and covers all of it.
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "scenario          mbzirc2020 from " + scenario + ", seed 2020"))
      << run.output;
  EXPECT_TRUE(Contains(run.output, "search area       90.0 m x 30.0 m")) << run.output;
  EXPECT_TRUE(Contains(run.output, "camera            640x480 px, hfov 90.0 deg")) << run.output;
  EXPECT_TRUE(Contains(run.output, "path length       ")) << run.output;
  EXPECT_TRUE(Contains(run.output, "covered fraction  100.0 % of the search area")) << run.output;
}

TEST(TalonPlanScenario, GivesTheSameFiguresAsTheMatchingOptions) {
  // Given the default scenario, whose arena and camera are the options' defaults.
  const CommandResult from_options = Talon("plan");
  const CommandResult from_scenario = Talon("plan --scenario " + DefaultScenario());
  ASSERT_EQ(from_options.exit_code, 0) << from_options.output;
  ASSERT_EQ(from_scenario.exit_code, 0) << from_scenario.output;

  // Then planning from it prints the options' figures after its own scenario line.
  const std::size_t figures = from_scenario.output.find('\n') + 1;
  EXPECT_EQ(from_scenario.output.substr(figures), from_options.output);
}

TEST(TalonPlanScenario, OptionsGivenExplicitlyOverrideTheScenario) {
  // When the arena box and field of view are given on the command line as well.
  const CommandResult run =
      Talon("plan --scenario " + DefaultScenario() + " --arena-box 60,30 --hfov-deg 60 --seed 7");

  // Then they win over the scenario's, and the seed over the scenario's 2020.
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, ", seed 7:")) << run.output;
  EXPECT_TRUE(Contains(run.output, "search area       50.0 m x 20.0 m")) << run.output;
  EXPECT_TRUE(Contains(run.output, "hfov 60.0 deg")) << run.output;
}

TEST(TalonPlanScenario, ReportsAMissingScenarioFileByNameAndExitsNonZero) {
  const std::string missing = (TempDir("missing") / "no_such_scenario.xml").string();

  const CommandResult run = Talon("plan --scenario " + missing);

  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, missing)) << run.output;
  EXPECT_FALSE(Contains(run.output, "path length")) << run.output;
}

TEST(TalonPlanScenario, ReportsAMalformedScenarioAsFileLineAndExitsNonZero) {
  // Given a scenario whose arena, on line 2, misspells an attribute.
  const std::filesystem::path path = TempDir("malformed") / "typo_scenario.xml";
  std::ofstream(path) << "<scenario name=\"typo\">\n"
                         "  <arena lenght_m=\"100\"/>\n"
                         "</scenario>\n";

  const CommandResult run = Talon("plan --scenario " + path.string());

  // Then the loader's message names the file and line, and nothing is planned.
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, path.string() + ":2:")) << run.output;
  EXPECT_TRUE(Contains(run.output, "lenght_m")) << run.output;
  EXPECT_FALSE(Contains(run.output, "path length")) << run.output;
}

TEST(TalonPlanScenario, ReportsAScenarioThatIsNotXmlAndExitsNonZero) {
  const std::filesystem::path path = TempDir("not_xml") / "broken.xml";
  std::ofstream(path) << "<scenario>\n  <arena\n";

  const CommandResult run = Talon("plan --scenario " + path.string());

  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, path.string() + ":")) << run.output;
}

TEST(TalonPlanScenario, WritesAnSvgOfThePlan) {
  const std::filesystem::path svg = TempDir("svg") / "plan.svg";

  const CommandResult run =
      Talon("plan --scenario " + DefaultScenario() + " --svg " + svg.string());

  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "svg               " + svg.string())) << run.output;
  std::ifstream in(svg);
  ASSERT_TRUE(in) << svg;
  std::stringstream text;
  text << in.rdbuf();
  const std::string content = text.str();
  EXPECT_TRUE(content.starts_with("<svg") || content.starts_with("<?xml")) << content.substr(0, 80);
}

TEST(TalonPlanScenario, ATeamScenarioDrawsEachUavsCellAndPath) {
  // Given the three-UAV scenario, when planning with an SVG,
  const std::string scenario =
      (std::filesystem::path(DefaultScenario()).parent_path() / "mbzirc2020_team.xml").string();
  const std::filesystem::path svg = TempDir("team") / "team.svg";
  const CommandResult run = Talon("plan --scenario " + scenario + " --svg " + svg.string());

  // then the 90 x 30 m search area is split into three 900 m^2 strips of one lane each,
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(Contains(run.output, "team              3 UAVs")) << run.output;
  for (const char* line : {"uav1            cell 900 m^2 around (50.0, 10.0), 1 lanes",
                           "uav2            cell 900 m^2 around (50.0, 20.0), 1 lanes",
                           "uav3            cell 900 m^2 around (50.0, 30.0), 1 lanes"}) {
    EXPECT_TRUE(Contains(run.output, line)) << line << "\n" << run.output;
  }
  // and the SVG shades three cells and draws three paths, one caption each.
  std::ifstream file(svg);
  std::stringstream text;
  text << file.rdbuf();
  const std::string body = text.str();
  int cells = 0;
  for (std::size_t at = body.find("fill-opacity=\"0.12\""); at != std::string::npos;
       at = body.find("fill-opacity=\"0.12\"", at + 1)) {
    ++cells;
  }
  EXPECT_EQ(cells, 3);
  EXPECT_TRUE(Contains(body, "UAV 3: cell 900.00 m^2"));
}

}  // namespace
