#include "nodes/leaves/select_target.hpp"

#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList SelectTarget::Ports() {
  return {bt::OutputPort<int>("target", "the balloon chosen (its world-model id)"),
          bt::InputPort<int>("min_consecutive", "3", "frames a balloon must be seen in a row")
              .AtLeast(1),
          bt::InputPort<int>("max_attempts", "6", "balloons approached this often are ignored")
              .AtLeast(1),
          bt::InputPort<double>("verify_beyond_m", "9.0",
                                "a balloon further than this counts only once its place is "
                                "verified: by the depth camera, or by sightings from places "
                                "apart (parallax)")
              .Positive()};
}

SelectTarget::SelectTarget(std::string name, const bt::NodeConfig& config)
    : SyncActionNode(std::move(name), config),
      target_(config, "target"),
      min_consecutive_(config, "min_consecutive"),
      max_attempts_(config, "max_attempts"),
      verify_beyond_m_(config, "verify_beyond_m") {}

bt::NodeStatus SelectTarget::OnTick() {
  MissionContext& mission = MissionOf(*this);
  const std::optional<int> nearest =
      mission.EngageableInView(min_consecutive_.Get(), max_attempts_.Get(), verify_beyond_m_.Get());
  if (!nearest) {
    SetFailureReason("no balloon worth engaging in view");
    return bt::NodeStatus::kFailure;
  }
  target_.Set(*nearest);
  mission.SetCurrentTarget(*nearest);
  return bt::NodeStatus::kSuccess;
}

}  // namespace talon::nodes
