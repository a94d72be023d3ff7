#pragma once

#include <string>

#include "control/team/task_manager.hpp"
#include "nodes/mission/mission_setup.hpp"
#include "sim/scenario.hpp"

namespace talon::tools {

/// What the team would know before the trial, read off the scenario: the arena's nets, the
/// UAV's take-off spot, the time limit and the number of balloons (the rules state it). No
/// balloon position crosses over.
nodes::MissionSetup MissionSetupFor(const sim::Scenario& scenario, int uav_index);

/// The team's task manager for a scenario with several UAVs: the search area each UAV would
/// sweep alone (setup's arena less its search margin), split among the UAVs from their
/// take-off spots, lanes along its longest edge.
control::TaskManager TaskManagerFor(const sim::Scenario& scenario,
                                    const nodes::MissionSetup& setup);

/// The perception colour preset ("red", "green" or "white") nearest the scenario's balloons.
std::string BalloonColourPreset(const sim::Scenario& scenario);

}  // namespace talon::tools
