#include "nodes/leaves/mission_leaf.hpp"

#include <cmath>
#include <numbers>

#include "bt/core/errors.hpp"

namespace talon::nodes {

MissionContext& MissionOf(const bt::TreeNode& node) {
  MissionContext* mission = node.FindService<MissionContext>();
  if (mission == nullptr) {
    throw bt::RuntimeError(
        "this leaf flies a vehicle and needs a mission: run the tree with `talon run`, or stub "
        "it in a dry run (--stub " +
        node.registration_id() + "=SUCCESS)");
  }
  return *mission;
}

BelievedBalloon& TargetOf(MissionContext& mission, int target_id) {
  BelievedBalloon* belief = mission.world_model().Find(target_id);
  if (belief == nullptr) {
    throw bt::RuntimeError("no balloon with id " + std::to_string(target_id) +
                           " in the world model (SelectTarget writes a valid one)");
  }
  return *belief;
}

double ToleranceRad(double degrees, const char* port_name) {
  if (!std::isfinite(degrees) || degrees < 0.0) {
    throw bt::RuntimeError(std::string("port '") + port_name +
                           "' must be a finite, non-negative angle in degrees, got " +
                           std::to_string(degrees));
  }
  return degrees * std::numbers::pi / 180.0;
}

double RequirePositive(double value, const char* port_name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw bt::RuntimeError(std::string("port '") + port_name + "' must be positive, got " +
                           std::to_string(value));
  }
  return value;
}

}  // namespace talon::nodes
