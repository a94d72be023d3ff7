#include "tools/mission/mission_config.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "bt/core/errors.hpp"
#include "perception/detection/colour_and_shape_detector.hpp"
#include "tools/mission/perception_config.hpp"
#include "tools/mission/runtime_config.hpp"
#include "tools/mission/world_model_config.hpp"

namespace talon::tools {
namespace {

constexpr const char* kColours = "balloon_colours";
constexpr const char* kCount = "balloon_count";
constexpr const char* kWorldModel = "world_model";
constexpr const char* kRuntime = "runtime";
constexpr const char* kPoleClearance = "pole_clearance";
constexpr const char* kTeam = "team";
constexpr const char* kSeparation = "separation";
constexpr const char* kTaskManager = "task_manager";

[[noreturn]] void Fail(const std::string& source, const std::string& what) {
  throw std::invalid_argument(source + ": " + what);
}

// Line and column of a byte offset, for nlohmann's parse errors (which give bytes).
std::string Position(const std::string& text, std::size_t byte) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

MissionConfig ParseMissionConfig(const std::string& text, const std::string& source_name) {
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    Fail(source_name + ":" + Position(text, error.byte == 0 ? 0 : error.byte - 1),
         std::string("not JSON (") + error.what() +
             "); expected an object like {\"balloon_colours\": [\"green\"], \"balloon_count\": 5}");
  }
  if (!json.is_object()) Fail(source_name, "expected a JSON object");
  MissionConfig config;
  config.source_path = source_name;
  std::vector<std::string> keys = {kColours,       kCount, kWorldModel, kRuntime,
                                   kPoleClearance, kTeam,  kSeparation, kTaskManager};
  keys.insert(keys.end(), PerceptionSectionNames().begin(), PerceptionSectionNames().end());
  for (const auto& [key, value] : json.items()) {
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      std::string expected;
      for (std::size_t i = 0; i < keys.size(); ++i)
        expected += (i == 0 ? "" : i + 1 == keys.size() ? " or " : ", ") + keys[i];
      Fail(source_name,
           "unknown key '" + key + "'; expected " + expected + bt::DidYouMean(key, keys));
    }
  }
  if (json.contains(kColours)) {
    const nlohmann::json& colours = json[kColours];
    if (!colours.is_array() || colours.empty()) {
      Fail(source_name, std::string(kColours) + " must be a non-empty list of colour names");
    }
    config.balloon_colours.clear();
    for (const nlohmann::json& colour : colours) {
      if (!colour.is_string()) Fail(source_name, std::string(kColours) + " holds a non-string");
      config.balloon_colours.push_back(colour.get<std::string>());
    }
    try {
      perception::ColourAndShapeDetectorParams::ForColours(config.balloon_colours);
    } catch (const std::invalid_argument& error) {
      Fail(source_name, std::string(kColours) + ": " + error.what());
    }
  }
  if (json.contains(kCount)) {
    const nlohmann::json& count = json[kCount];
    if (!count.is_number_integer() || count.get<long long>() < 0 || count.get<long long>() > 100) {
      Fail(source_name,
           std::string(kCount) + " must be a whole number from 0 to 100, not " + count.dump());
    }
    config.balloon_count = count.get<int>();
  }
  if (json.contains(kWorldModel)) {
    config.world_model = ParseWorldModelParams(json[kWorldModel], source_name);
  }
  if (json.contains(kRuntime)) ApplyRuntimeParams(json[kRuntime], source_name, config.runtime);
  if (json.contains(kPoleClearance)) {
    ApplyPoleClearanceParams(json[kPoleClearance], source_name, config.runtime);
  }
  if (json.contains(kTeam)) ApplyTeamParams(json[kTeam], source_name, config.runtime);
  if (json.contains(kSeparation)) {
    ApplySeparationParams(json[kSeparation], source_name, config.runtime);
  }
  if (json.contains(kTaskManager)) {
    ApplyTaskManagerParams(json[kTaskManager], source_name, config.runtime);
  }
  for (const std::string& section : PerceptionSectionNames()) {
    if (json.contains(section)) {
      ApplyPerceptionSection(section, json[section], source_name, config.runtime.perception);
    }
  }
  return config;
}

MissionConfig LoadMissionConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) Fail(path, "cannot read the mission configuration");
  std::stringstream text;
  text << in.rdbuf();
  return ParseMissionConfig(text.str(), path);
}

}  // namespace talon::tools
