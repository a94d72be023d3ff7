#include "nodes/leaves/land.hpp"

#include <algorithm>
#include <cmath>

#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList Land::Ports() {
  return {bt::InputPort<double>("descent_m_s", "0.6", "vertical speed down").Positive(),
          bt::InputPort<double>("touchdown_height_m", "1.5",
                                "highest the estimate may read on the ground (GNSS error)")
              .Positive(),
          bt::InputPort<double>("touchdown_rise_m", "1.2",
                                "when the mission started on the ground (its first estimate no "
                                "higher than touchdown_height_m), the estimate may also read up "
                                "to this above that first reading on the ground: the GNSS bias "
                                "walks less than that in a mission, but may exceed "
                                "touchdown_height_m outright")
              .NonNegative(),
          bt::InputPort<double>("settle_s", "1.0", "time standing still that counts as landed")
              .NonNegative(),
          bt::InputPort<double>("timeout_s", "60", "fail if not landed by then").Positive()};
}

Land::Land(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      descent_m_s_(config, "descent_m_s"),
      touchdown_height_m_(config, "touchdown_height_m"),
      touchdown_rise_m_(config, "touchdown_rise_m"),
      settle_s_(config, "settle_s"),
      timeout_s_(config, "timeout_s") {}

bt::NodeStatus Land::OnStart() {
  still_since_s_ = -1.0;
  give_up_s_ = now_s() + timeout_s_.Get();
  return OnRunning();
}

bt::NodeStatus Land::OnRunning() {
  MissionContext& mission = MissionOf(*this);
  const PoseEstimate& pose = mission.pose();
  // Touchdown is when a commanded descent no longer moves the vehicle down: the estimated
  // height alone cannot tell, being off by the GNSS error, and the estimated speed is too
  // noisy to stay under a tight threshold for a whole second. So: no clear vertical speed,
  // and the estimated height has moved by less than kStillHeight_m since the window began.
  constexpr double kStillHeight_m = 0.15;
  constexpr double kStillSpeed_m_s = 0.25;
  const double touchdown_height_m = touchdown_height_m_.Get();
  const std::optional<PoseEstimate>& start = mission.start_pose();
  const bool started_on_ground = start && start->p_WB.z() <= touchdown_height_m;
  const bool near_ground =
      pose.p_WB.z() <= touchdown_height_m ||
      (started_on_ground && pose.p_WB.z() - start->p_WB.z() <= touchdown_rise_m_.Get());
  const bool low = near_ground && std::abs(pose.v_WB.z()) < kStillSpeed_m_s;
  if (!low || (still_since_s_ >= 0.0 && std::abs(pose.p_WB.z() - still_z_m_) > kStillHeight_m)) {
    still_since_s_ = -1.0;
  }
  if (low && still_since_s_ < 0.0) {
    still_since_s_ = now_s();
    still_z_m_ = pose.p_WB.z();
  }
  if (still_since_s_ >= 0.0 && now_s() - still_since_s_ >= settle_s_.Get()) {
    return bt::NodeStatus::kSuccess;
  }
  if (now_s() >= give_up_s_) {
    SetFailureReason("not on the ground by the timeout");
    return bt::NodeStatus::kFailure;
  }
  control::VelocityCommand command;
  const double descent_m_s = descent_m_s_.Get();
  // Slow for the last metre so the touchdown is gentle.
  command.v_WB.z() = -std::min(descent_m_s, std::max(0.5 * pose.p_WB.z(), 0.3));
  mission.Command(command);
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
