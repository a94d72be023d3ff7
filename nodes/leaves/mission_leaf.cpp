#include "nodes/leaves/mission_leaf.hpp"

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

}  // namespace talon::nodes
