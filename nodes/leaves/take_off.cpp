#include "nodes/leaves/take_off.hpp"

#include <algorithm>
#include <cmath>

#include "bt/core/port_info.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList TakeOff::Ports() {
  return {
      bt::InputPort<double>("altitude_m", "4.0", "climb to this height above the ground"),
      bt::InputPort<double>("climb_speed_m_s", "1.0", "vertical speed").Positive(),
      bt::InputPort<double>("tolerance_m", "0.2", "succeed this close to the altitude").Positive(),
      bt::InputPort<double>("timeout_s", "30", "fail if not there by then").Positive()};
}

TakeOff::TakeOff(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      altitude_m_(config, "altitude_m"),
      climb_speed_m_s_(config, "climb_speed_m_s"),
      tolerance_m_(config, "tolerance_m"),
      timeout_s_(config, "timeout_s") {}

bt::NodeStatus TakeOff::OnStart() {
  const MissionContext& mission = MissionOf(*this);
  mission.geofence().RequireAltitudeInside(altitude_m_.Get());
  p_W_start_ = mission.pose().p_WB;
  give_up_s_ = now_s() + timeout_s_.Get();
  return OnRunning();
}

bt::NodeStatus TakeOff::OnRunning() {
  MissionContext& mission = MissionOf(*this);
  const Eigen::Vector3d& p_WB = mission.pose().p_WB;
  const double altitude_m = altitude_m_.Get();
  if (std::abs(p_WB.z() - altitude_m) <= tolerance_m_.Get()) return bt::NodeStatus::kSuccess;
  if (now_s() >= give_up_s_) {
    SetFailureReason("not at the altitude by the timeout");
    return bt::NodeStatus::kFailure;
  }
  const double climb_m_s = climb_speed_m_s_.Get();
  control::VelocityCommand command;
  // Proportional on the remaining height so the climb ends without overshoot; the
  // horizontal term holds the take-off spot against wind.
  command.v_WB.z() = std::clamp(1.0 * (altitude_m - p_WB.z()), -climb_m_s, climb_m_s);
  command.v_WB.head<2>() = (p_W_start_.head<2>() - p_WB.head<2>()) * 0.5;
  mission.Command(command);
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
