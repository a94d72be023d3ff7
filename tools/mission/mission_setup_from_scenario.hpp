#pragma once

#include <string>

#include "control/team/task_manager.hpp"
#include "nodes/mission/mission_setup.hpp"
#include "sim/scenario.hpp"

namespace talon::tools {

/// What the team would know before the trial, read off the scenario: the arena's nets, the
/// UAV's take-off spot and the time limit; the number of balloons comes from the mission
/// configuration (the rules state it). No balloon crosses over.
nodes::MissionSetup MissionSetupFor(const sim::Scenario& scenario, int uav_index,
                                    int balloons_expected);

/// The team's task manager for a scenario with several UAVs: the search area each UAV would
/// sweep alone (setup's arena less its search margin), split among the UAVs from their
/// take-off spots, lanes along its longest edge, with params (the mission configuration's
/// task_manager section).
control::TaskManager TaskManagerFor(const sim::Scenario& scenario, const nodes::MissionSetup& setup,
                                    const control::TaskManager::Params& params = {});

}  // namespace talon::tools
