#include "nodes/leaves/land.hpp"

#include <algorithm>
#include <cmath>

#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList Land::Ports() {
  return {bt::InputPort<double>("descent_mps", "0.6", "vertical speed down"),
          bt::InputPort<double>("touchdown_height_m", "1.5",
                                "highest the estimate may read on the ground (GNSS error)"),
          bt::InputPort<double>("settle_s", "1.0", "time standing still that counts as landed"),
          bt::InputPort<double>("timeout_s", "60", "fail if not landed by then")};
}

Land::Land(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      descent_mps_(config, "descent_mps"),
      touchdown_height_m_(config, "touchdown_height_m"),
      settle_s_(config, "settle_s"),
      timeout_s_(config, "timeout_s") {}

bt::NodeStatus Land::OnStart() {
  still_since_s_ = -1.0;
  give_up_s_ = now_s() + RequirePositive(timeout_s_.Get(), "timeout_s");
  return OnRunning();
}

bt::NodeStatus Land::OnRunning() {
  MissionContext& mission = MissionOf(*this);
  const PoseEstimate& pose = mission.pose();
  // Touchdown is when a commanded descent no longer moves the vehicle: the estimated height
  // alone cannot tell, being off by the GNSS error.
  const bool still_on_ground =
      pose.p_WB.z() <= touchdown_height_m_.Get() && pose.v_WB.norm() < 0.15;
  if (!still_on_ground) {
    still_since_s_ = -1.0;
  } else if (still_since_s_ < 0.0) {
    still_since_s_ = now_s();
  }
  if (still_since_s_ >= 0.0 && now_s() - still_since_s_ >= settle_s_.Get()) {
    return bt::NodeStatus::kSuccess;
  }
  if (now_s() >= give_up_s_) {
    SetFailureReason("not on the ground by the timeout");
    return bt::NodeStatus::kFailure;
  }
  control::VelocityCommand command;
  const double descent_mps = RequirePositive(descent_mps_.Get(), "descent_mps");
  // Slow for the last metre so the touchdown is gentle.
  command.v_WB.z() = -std::min(descent_mps, std::max(0.5 * pose.p_WB.z(), 0.3));
  mission.Command(command);
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
