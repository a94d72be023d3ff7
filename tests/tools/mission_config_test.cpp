// The mission configuration: what the team is told (tools/mission/mission_config.cpp).
#include "tools/mission/mission_config.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace talon::tools {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseMissionConfig(text, "m.json");
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(MissionConfig, DefaultsAreFiveGreenBalloonsAsCompeted) {
  const MissionConfig config;
  EXPECT_EQ(config.balloon_colours, std::vector<std::string>{"green"});
  EXPECT_EQ(config.balloon_count, 5);
}

TEST(MissionConfig, ReadsColoursAndCountAndKeepsDefaultsForWhatIsAbsent) {
  const MissionConfig both =
      ParseMissionConfig(R"({"balloon_colours": ["white", "red"], "balloon_count": 3})", "m.json");
  EXPECT_EQ(both.balloon_colours, (std::vector<std::string>{"white", "red"}));
  EXPECT_EQ(both.balloon_count, 3);
  EXPECT_EQ(both.source_path, "m.json");
  const MissionConfig count_only = ParseMissionConfig(R"({"balloon_count": 2})", "m.json");
  EXPECT_EQ(count_only.balloon_colours, std::vector<std::string>{"green"});
}

TEST(MissionConfig, ShippedFilesLoad) {
  for (const char* name : {"mbzirc2020", "white_balloons", "red_balloons"}) {
    const MissionConfig config =
        LoadMissionConfig(std::string(TALON_TREES_DIR) + "/missions/" + name + ".json");
    EXPECT_EQ(config.balloon_count, 5) << name;
    EXPECT_EQ(config.balloon_colours.size(), 1u) << name;
  }
}

TEST(MissionConfig, BadInputIsAnErrorNamingTheFileAndTheProblem) {
  struct Case {
    const char* text;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"{\n  \"balloon_count\": 5,\n}", "m.json:3:1: not JSON"},
      {"[1, 2]", "m.json: expected a JSON object"},
      {R"({"balloon_colors": ["red"]})",
       "unknown key 'balloon_colors'; expected balloon_colours "
       "or balloon_count; did you mean 'balloon_colours'?"},
      {R"({"balloons": 5})", "unknown key 'balloons'"},
      {R"({"balloon_colours": []})", "balloon_colours must be a non-empty list"},
      {R"({"balloon_colours": "red"})", "balloon_colours must be a non-empty list"},
      {R"({"balloon_colours": [3]})", "balloon_colours holds a non-string"},
      {R"({"balloon_colours": ["blue"]})", "m.json: balloon_colours: "},
      {R"({"balloon_count": -1})", "balloon_count must be a whole number from 0 to 100, not -1"},
      {R"({"balloon_count": 2.5})", "balloon_count must be a whole number"},
      {R"({"balloon_count": "5"})", "balloon_count must be a whole number"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(c.text);
    EXPECT_NE(error.find(c.message), std::string::npos) << c.text << " -> " << error;
  }
  EXPECT_NE(ErrorOf("").find("not JSON"), std::string::npos);
}

TEST(MissionConfig, AMissingFileIsAnError) {
  try {
    LoadMissionConfig("/no/such/mission.json");
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("/no/such/mission.json: cannot read"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace talon::tools
