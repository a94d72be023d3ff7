#include "nodes/leaves/return_home.hpp"

#include <algorithm>

#include "bt/core/port_info.hpp"
#include "control/frames/attitude.hpp"
#include "control/guidance/go_to_point.hpp"
#include "control/guidance/yaw_controller.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList ReturnHome::Ports() {
  return {bt::InputPort<double>("altitude_m", "5.0",
                                "height to fly home at: above every pole on the way (the "
                                "scenarios' highest balloon is centred 4 m up, its bare pole's "
                                "top 3.8 m, and the airframe reaches 0.3 m below its own "
                                "centre; the rules allow up to 5 m)"),
          bt::InputPort<double>("speed_m_s", "2.0", "cruise speed").Positive(),
          bt::InputPort<double>("tolerance_m", "0.5", "succeed this close to home").Positive(),
          bt::InputPort<double>("timeout_s", "120", "fail if not home by then").Positive(),
          bt::InputPort<double>("climb_speed_m_s", "1.0",
                                "fastest climb or descent toward altitude_m on the way")
              .Positive(),
          bt::InputPort<double>("altitude_gain_per_s", "1.0",
                                "vertical speed per metre of height error, up to "
                                "climb_speed_m_s")
              .Positive()};
}

ReturnHome::ReturnHome(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      altitude_m_(config, "altitude_m"),
      speed_m_s_(config, "speed_m_s"),
      tolerance_m_(config, "tolerance_m"),
      timeout_s_(config, "timeout_s"),
      climb_speed_m_s_(config, "climb_speed_m_s"),
      altitude_gain_per_s_(config, "altitude_gain_per_s") {}

bt::NodeStatus ReturnHome::OnStart() {
  MissionOf(*this).geofence().RequireAltitudeInside(altitude_m_.Get());
  give_up_s_ = now_s() + timeout_s_.Get();
  MissionOf(*this).SetCurrentTarget(std::nullopt);
  return OnRunning();
}

bt::NodeStatus ReturnHome::OnRunning() {
  MissionContext& mission = MissionOf(*this);
  Eigen::Vector3d p_W_goal = mission.setup().p_W_home;
  p_W_goal.z() = altitude_m_.Get();
  const control::UavState state = mission.state();
  const Eigen::Vector3d to_goal = p_W_goal - state.p_WB;
  if (to_goal.norm() <= tolerance_m_.Get()) return bt::NodeStatus::kSuccess;
  if (now_s() >= give_up_s_) {
    SetFailureReason("not home by the timeout");
    return bt::NodeStatus::kFailure;
  }
  control::VelocityCommand command;
  const Eigen::Vector3d p_W_level_goal(p_W_goal.x(), p_W_goal.y(), state.p_WB.z());
  command.v_WB = control::GoToPointVelocity_W(state.p_WB, p_W_level_goal, speed_m_s_.Get(), 1.0);
  command.v_WB.z() = std::clamp(altitude_gain_per_s_.Get() * to_goal.z(), -climb_speed_m_s_.Get(),
                                climb_speed_m_s_.Get());
  if (to_goal.head<2>().norm() > 1.0) {
    command.yaw_rate_rad_s = control::YawController{}.Command(control::Attitude::YawOf(state.R_WB),
                                                              std::atan2(to_goal.y(), to_goal.x()));
  }
  mission.Command(command);
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
