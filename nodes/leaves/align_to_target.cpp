#include "nodes/leaves/align_to_target.hpp"

#include <cmath>

#include "bt/core/port_info.hpp"
#include "control/frames/angles.hpp"
#include "control/frames/attitude.hpp"
#include "control/guidance/yaw_controller.hpp"
#include "nodes/leaves/mission_leaf.hpp"

namespace talon::nodes {

bt::PortList AlignToTarget::Ports() {
  return {bt::InputPort<int>("target", "the balloon to face"),
          bt::InputPort<double>("tolerance_deg", "5.0", "bearing error to accept").NonNegative(),
          bt::InputPort<double>("timeout_s", "10", "fail if not aligned by then").Positive()};
}

AlignToTarget::AlignToTarget(std::string name, const bt::NodeConfig& config)
    : StatefulActionNode(std::move(name), config),
      target_(config, "target"),
      tolerance_deg_(config, "tolerance_deg"),
      timeout_s_(config, "timeout_s") {}

bt::NodeStatus AlignToTarget::OnStart() {
  give_up_s_ = now_s() + timeout_s_.Get();
  MissionOf(*this).SetCurrentTarget(target_.Get());
  return OnRunning();
}

bt::NodeStatus AlignToTarget::OnRunning() {
  MissionContext& mission = MissionOf(*this);
  const BelievedBalloon& target = TargetOf(mission, target_.Get());
  const control::UavState state = mission.state();
  const double yaw_rad = control::Attitude::YawOf(state.R_WB);
  double bearing_error_rad = 0.0;  // counter-clockwise positive, like yaw
  if (target.in_view) {
    // The pixel's ray, the lens's distortion undone. Image x grows to the right, which is
    // clockwise seen from above.
    const Eigen::Vector3d ray_C = mission.camera().PixelToRay_C(target.pixel_px);
    bearing_error_rad = -std::atan2(ray_C.x(), ray_C.z());
  } else {
    const Eigen::Vector3d to_target = target.p_W - state.p_WB;
    bearing_error_rad = control::WrapAngle(std::atan2(to_target.y(), to_target.x()) - yaw_rad);
  }
  const double tolerance_rad = control::DegToRad(tolerance_deg_.Get());
  if (target.in_view && std::abs(bearing_error_rad) <= tolerance_rad) {
    return bt::NodeStatus::kSuccess;
  }
  if (now_s() >= give_up_s_) {
    SetFailureReason(target.in_view ? "not aligned by the timeout" : "the target is not in view");
    return bt::NodeStatus::kFailure;
  }
  control::VelocityCommand command;
  command.yaw_rate_rad_s = control::YawController{}.Command(yaw_rad, yaw_rad + bearing_error_rad);
  mission.Command(command);
  return bt::NodeStatus::kRunning;
}

}  // namespace talon::nodes
