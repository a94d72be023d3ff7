#include "nodes/leaves/select_route_target.hpp"

#include <limits>

#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList SelectRouteTarget::Ports() {
  return {bt::OutputPort<int>("target", "the balloon to fly to next (its world-model id)"),
          bt::InputPort<int>("max_attempts", "6", "balloons approached this often are skipped")
              .AtLeast(1)};
}

SelectRouteTarget::SelectRouteTarget(std::string name, const bt::NodeConfig& config)
    : SyncActionNode(std::move(name), config),
      target_(config, "target"),
      max_attempts_(config, "max_attempts") {}

bt::NodeStatus SelectRouteTarget::OnTick() {
  MissionContext& mission = MissionOf(*this);
  const Eigen::Vector3d& p_WB = mission.pose().p_WB;
  const BelievedBalloon* nearest = nullptr;
  double nearest_m = std::numeric_limits<double>::infinity();
  for (const BelievedBalloon& belief : mission.world_model().balloons()) {
    if (belief.popped || belief.refuted || belief.attempts >= max_attempts_.Get()) continue;
    const double distance_m = (belief.p_W - p_WB).norm();
    if (distance_m < nearest_m) {
      nearest = &belief;
      nearest_m = distance_m;
    }
  }
  if (nearest == nullptr) {
    SetFailureReason("no balloon left on the route");
    return bt::NodeStatus::kFailure;
  }
  target_.Set(nearest->id);
  mission.SetCurrentTarget(nearest->id);
  return bt::NodeStatus::kSuccess;
}

}  // namespace talon::nodes
