#pragma once

#include <string>
#include <vector>

#include "nodes/mission/mission_runtime.hpp"
#include "nodes/world_model/world_model.hpp"

namespace talon::tools {

/// What the team is told before a trial, not what the simulator knows: the colours of the
/// balloons to look for and how many there are; and, optionally, how the UAV weighs what it
/// sees (tools/mission/world_model_config.hpp), the mission loop's tunables and the poles'
/// clearance (tools/mission/runtime_config.hpp). A JSON file the user edits
/// (trees/missions/*.json), e.g.
///   {"balloon_colours": ["green"], "balloon_count": 5, "world_model": {"max_range_m": 12},
///    "runtime": {"max_pole_lean_m": 3}, "pole_clearance": {"clearance_m": 2.5},
///    "tracker": {"min_hits": 2}}
/// The defaults are MBZIRC 2020 Challenge 1 as competed: five green balloons.
struct MissionConfig {
  /// Perception colour presets (perception/detection/colour_class_spec.hpp: red, green, white).
  std::vector<std::string> balloon_colours = {"green"};
  int balloon_count = 5;
  /// The world model's parameters: WorldModel::Params' defaults, each overridable by key.
  nodes::WorldModel::Params world_model;
  /// The mission loop's parameters: MissionParams' defaults, its scalar fields ("runtime"),
  /// its pole clearance ("pole_clearance") and perception ("detector", "tracker",
  /// "box_filter", "localiser": tools/mission/perception_config.hpp) overridable by key. Its
  /// world_model and detector colours are not read from here: a run sets them from the fields
  /// above.
  nodes::MissionParams runtime;
  /// Where it was read from ("" for the defaults), for messages and campaign keys.
  std::string source_path;
};

/// Reads a mission configuration. Throws std::invalid_argument with the file and what is
/// wrong: unreadable, not JSON (with the line and column), an unknown key (naming the nearest
/// known one), a colour that is not a preset, a count that is not a whole number in 0..100, a
/// world_model, runtime, pole_clearance or perception parameter that is unknown or out of
/// its range.
MissionConfig LoadMissionConfig(const std::string& path);

/// The same from text; `source_name` names it in messages.
MissionConfig ParseMissionConfig(const std::string& text, const std::string& source_name);

}  // namespace talon::tools
