// The mission configuration: what the team is told (tools/mission/mission_config.cpp).
#include "tools/mission/mission_config.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/mission/perception_config.hpp"
#include "tools/mission/runtime_config.hpp"
#include "tools/mission/world_model_config.hpp"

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
       "unknown key 'balloon_colors'; expected balloon_colours, balloon_count, world_model, "
       "runtime, pole_clearance, team, separation, task_manager, detector, tracker, box_filter "
       "or localiser; did you mean 'balloon_colours'?"},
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

TEST(MissionConfig, WorldModelParametersOverrideTheirDefaultsOneByOne) {
  const nodes::WorldModel::Params defaults;
  const MissionConfig config = ParseMissionConfig(
      R"({"world_model": {"parallax_refute_ratio": 1.9, "refuted_after": 5, "max_range_m": 12}})",
      "m.json");
  EXPECT_DOUBLE_EQ(config.world_model.parallax_refute_ratio, 1.9);
  EXPECT_EQ(config.world_model.refuted_after, 5);
  EXPECT_DOUBLE_EQ(config.world_model.max_range_m, 12.0);
  EXPECT_DOUBLE_EQ(config.world_model.gate_m, defaults.gate_m);
  EXPECT_DOUBLE_EQ(config.world_model.parallax_agree_ratio, defaults.parallax_agree_ratio);
  EXPECT_EQ(config.balloon_count, 5);
}

TEST(MissionConfig, EveryWorldModelKeyReadsBackWhatWasWritten) {
  // Each key written with a value of its own (a tenth more than the default, or one more) must come
  // back on that key: a table row pointing at the wrong field would swap two of them.
  const nlohmann::json defaults = WorldModelParamsJson(nodes::WorldModel::Params{});
  ASSERT_EQ(defaults.size(), WorldModelParamKeys().size());
  for (const std::string& key : WorldModelParamKeys()) {
    nlohmann::json changed = defaults;
    changed[key] = defaults[key].is_number_integer()
                       ? nlohmann::json(defaults[key].get<int>() + 1)
                       : nlohmann::json(defaults[key].get<double>() * 1.1);
    const nlohmann::json text = {{"world_model", {{key, changed[key]}}}};
    const MissionConfig config = ParseMissionConfig(text.dump(), "m.json");
    EXPECT_EQ(WorldModelParamsJson(config.world_model), changed) << key;
  }
}

TEST(MissionConfig, BadWorldModelParametersAreErrorsNamingTheKey) {
  struct Case {
    const char* text;
    const char* message;
  };
  const std::vector<Case> cases = {
      {R"({"world_model": 3})", "m.json: world_model: expected an object of parameters"},
      {R"({"world_model": {"paralax_refute_ratio": 2}})",
       "unknown parameter 'paralax_refute_ratio'; did you mean 'parallax_refute_ratio'?"},
      {R"({"world_model": {"gate_m": "wide"}})", "gate_m must be a finite number, not \"wide\""},
      {R"({"world_model": {"refuted_after": 2.5}})", "refuted_after must be a whole number"},
      {R"({"world_model": {"refuted_after": 99999999999}})",
       "refuted_after must be a whole number"},
      {R"({"world_model": {"refuted_after": 0}})", "m.json: world_model: WorldModel: "},
      {R"({"world_model": {"parallax_agree_ratio": 0.9}})", "parallax_agree_ratio above 1"},
      {R"({"world_model": {"gate_m": -1}})", "must be positive"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(c.text);
    EXPECT_NE(error.find(c.message), std::string::npos) << c.text << " -> " << error;
  }
}

// Each key of a section written with a value of its own (a tenth more than the default, or one
// more) must come back on that key: a table row pointing at the wrong field would swap two.
void ExpectEveryKeyReadsBack(const char* section, const nlohmann::json& defaults,
                             const std::vector<std::string>& keys,
                             nlohmann::json (*read_back)(const MissionConfig&)) {
  ASSERT_EQ(defaults.size(), keys.size()) << section;
  for (const std::string& key : keys) {
    nlohmann::json changed = defaults;
    changed[key] = defaults[key].is_number_integer()
                       ? nlohmann::json(defaults[key].get<int>() + 1)
                       : nlohmann::json(defaults[key].get<double>() * 1.1 + 0.01);
    const nlohmann::json text = {{section, {{key, changed[key]}}}};
    const MissionConfig config = ParseMissionConfig(text.dump(), "m.json");
    EXPECT_EQ(read_back(config), changed) << section << "." << key;
  }
}

TEST(MissionConfig, EveryRuntimeAndPoleClearanceKeyReadsBackWhatWasWritten) {
  const nodes::MissionParams defaults;
  ExpectEveryKeyReadsBack("runtime", RuntimeParamsJson(defaults), RuntimeParamKeys(),
                          [](const MissionConfig& c) { return RuntimeParamsJson(c.runtime); });
  ExpectEveryKeyReadsBack(
      "pole_clearance", PoleClearanceParamsJson(defaults), PoleClearanceParamKeys(),
      [](const MissionConfig& c) { return PoleClearanceParamsJson(c.runtime); });
  ExpectEveryKeyReadsBack("team", TeamParamsJson(defaults), TeamParamKeys(),
                          [](const MissionConfig& c) { return TeamParamsJson(c.runtime); });
  ExpectEveryKeyReadsBack("separation", SeparationParamsJson(defaults), SeparationParamKeys(),
                          [](const MissionConfig& c) { return SeparationParamsJson(c.runtime); });
  ExpectEveryKeyReadsBack("task_manager", TaskManagerParamsJson(defaults), TaskManagerParamKeys(),
                          [](const MissionConfig& c) { return TaskManagerParamsJson(c.runtime); });
}

TEST(MissionConfig, RuntimeDefaultsAreMissionParamsDefaults) {
  const MissionConfig config = ParseMissionConfig("{}", "m.json");
  EXPECT_EQ(RuntimeParamsJson(config.runtime), RuntimeParamsJson(nodes::MissionParams{}));
  EXPECT_DOUBLE_EQ(config.runtime.max_pole_lean_m, 2.25);
  EXPECT_EQ(config.runtime.kept_depth_images, 4);
  EXPECT_DOUBLE_EQ(config.runtime.poles.clearance_m, 2.0);
}

TEST(MissionConfig, BadRuntimeAndPoleClearanceParametersAreErrorsNamingTheKey) {
  struct Case {
    const char* text;
    const char* message;
  };
  const std::vector<Case> cases = {
      {R"({"runtime": []})", "m.json: runtime: expected an object of parameters"},
      {R"({"runtime": {"max_pole_lean": 3}})",
       "unknown parameter 'max_pole_lean'; did you mean 'max_pole_lean_m'?"},
      {R"({"runtime": {"tick_period_s": 0}})", "m.json: runtime: MissionParams: tick_period_s"},
      {R"({"runtime": {"kept_depth_images": 0}})", "kept_depth_images must be in 1..64"},
      {R"({"runtime": {"kept_depth_images": 1.5}})", "kept_depth_images must be a whole number"},
      {R"({"runtime": {"pole_lean_step_m": 0.001}})", "at most 100"},
      {R"({"runtime": {"bare_pole_height_m": -1}})",
       "bare_pole_height_m must be finite and not negative"},
      {R"({"runtime": {"max_view_age_s": "soon"}})", "max_view_age_s must be a finite number"},
      {R"({"pole_clearance": {"clearance_m": -1}})",
       "m.json: pole_clearance: control/safety/pole_clearance.cpp"},
      {R"({"pole_clearance": {"clearence_m": 2}})", "did you mean 'clearance_m'?"},
      {R"({"team": {"manager_silence_s": 0}})",
       "m.json: team: TeamMember: manager_silence_s must be positive and finite"},
      {R"({"team": {"neighbor_timeout_s": 5}})", "did you mean 'neighbour_timeout_s'?"},
      {R"({"team": {"shared_edge_m": -1}})",
       "m.json: team: TeamMember: shared_edge_m must be finite and >= 0"},
      {R"({"separation": {"influence_m": 4}})", "m.json: separation:"},
      {R"({"task_manager": {"silence_gaps": -1}})", "silence_gaps must be finite and >= 0, got -1"},
      {R"({"task_manager": {"coverage_cell_m": 0}})", "m.json: task_manager:"},
      {R"({"task_manager": {"claim_radius": 8}})", "did you mean 'claim_radius_m'?"},
      {R"({"pole_clerance": {}})", "unknown key 'pole_clerance'"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(c.text);
    EXPECT_NE(error.find(c.message), std::string::npos) << c.text << " -> " << error;
  }
}

TEST(MissionConfig, EveryPerceptionKeyReadsBackWhatWasWritten) {
  const nlohmann::json defaults = PerceptionParamsJson(perception::BalloonPipelineParams{});
  for (const std::string& section : PerceptionSectionNames()) {
    const std::vector<std::string> keys = PerceptionParamKeys(section);
    ASSERT_EQ(defaults.at(section).size(), keys.size()) << section;
    for (const std::string& key : keys) {
      nlohmann::json changed = defaults.at(section);
      const nlohmann::json& was = changed[key];
      changed[key] = was.is_boolean()          ? nlohmann::json(!was.get<bool>())
                     : was.is_number_integer() ? nlohmann::json(was.get<int>() + 1)
                                               : nlohmann::json(was.get<double>() * 1.01);
      const nlohmann::json text = {{section, {{key, changed[key]}}}};
      const MissionConfig config = ParseMissionConfig(text.dump(), "m.json");
      EXPECT_EQ(PerceptionParamsJson(config.runtime.perception).at(section), changed)
          << section << "." << key;
    }
  }
}

TEST(MissionConfig, BadPerceptionParametersAreErrorsNamingTheSectionAndKey) {
  struct Case {
    const char* text;
    const char* message;
  };
  const std::vector<Case> cases = {
      {R"({"tracker": {"min_hit": 2}})",
       "m.json: tracker: unknown parameter 'min_hit'; did you "
       "mean 'min_hits'?"},
      {R"({"tracker": {"match_class": 1}})", "match_class must be true or false, not 1"},
      {R"({"detector": {"coarse_stride": 9}})",
       "m.json: detector: ColourAndShapeDetectorParams: "
       "coarse_stride must be in 0 (auto)..8"},
      {R"({"localiser": {"diameter_m": 0}})", "m.json: localiser: "},
      {R"({"box_filter": {"centre_measurement_std_px": -1}})", "m.json: box_filter: "},
      {R"({"localizer": {}})", "did you mean 'localiser'?"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(c.text);
    EXPECT_NE(error.find(c.message), std::string::npos) << c.text << " -> " << error;
  }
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
