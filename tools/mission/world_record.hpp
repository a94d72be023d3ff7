#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "nodes/mission/mission_runtime.hpp"
#include "sim/sim_event.hpp"
#include "sim/world.hpp"

namespace talon::tools {

/// A trace's world snapshot (`"type":"world"`, tools/viewer/README.md): every UAV's true and
/// estimated pose, the balloons as they really are, and each UAV's beliefs, detections,
/// target and search area. `runtimes[k]` is UAV k's mission loop.
nlohmann::json WorldRecord(const sim::World& world,
                           const std::vector<const nodes::MissionRuntime*>& runtimes);

/// A trace's event record (`"type":"event"`): a pop, crash, net contact or UAV failure.
nlohmann::json EventRecord(const sim::SimEvent& event);

}  // namespace talon::tools
