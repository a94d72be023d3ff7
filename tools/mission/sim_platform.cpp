#include "tools/mission/sim_platform.hpp"

namespace talon::tools {
namespace {

/// Without an image for this long, the camera counts as down.
constexpr double kCameraSilence_s = 0.5;

}  // namespace

SimPlatform::SimPlatform(sim::World& world, int uav_index) : world_(world), uav_index_(uav_index) {
  const sim::UavSpec& spec = world.scenario().uavs.at(uav_index);
  description_.name = spec.name;
  description_.forward_camera = world.camera_model(uav_index, 0).intrinsics();
  description_.p_BC = spec.cameras.at(0).p_BC;
  const sim::MultirotorParams& airframe = spec.multirotor;
  description_.p_BS = airframe.spike_base_B + airframe.spike_length_m * Eigen::Vector3d::UnitX();
  // The mission reads the forward camera alone; the others would be rendered for nothing.
  for (std::size_t c = 1; c < spec.cameras.size(); ++c)
    world.SetCameraStreaming(uav_index, static_cast<int>(c), false);
}

nodes::PoseEstimate SimPlatform::pose() const {
  const sim::EstimatedState& estimate = world_.estimated_state(uav_index_);
  nodes::PoseEstimate pose;
  // The instant the estimate describes, not when it arrived (latency_ms earlier).
  pose.time_s = estimate.time_s;
  pose.p_WB = estimate.p_WB;
  pose.v_WB = estimate.v_WB;
  pose.q_WB = estimate.q_WB;
  pose.w_WB_B = estimate.w_WB_B;
  return pose;
}

std::vector<nodes::CameraImage> SimPlatform::TakeCameraImages() {
  std::vector<nodes::CameraImage> images;
  for (sim::CameraFrame& frame : world_.TakeCameraFrames(uav_index_)) {
    if (frame.camera_index != 0) continue;
    images.push_back({frame.time_s, std::move(frame.image), frame.X_WC});
    last_image_s_ = frame.time_s;
    if (image_sink_) image_sink_(images.back());
  }
  return images;
}

std::vector<nodes::DepthImage> SimPlatform::TakeDepthImages() {
  std::vector<nodes::DepthImage> images;
  // Only a depth camera registered to the forward camera is the mission's.
  const sim::UavSpec& spec = world_.scenario().uavs.at(uav_index_);
  if (!world_.has_depth_camera(uav_index_) || spec.depth.camera != spec.cameras.at(0).name) {
    return images;
  }
  const perception::CameraIntrinsics& intrinsics =
      world_.depth_camera_model(uav_index_).intrinsics();
  for (sim::DepthFrame& frame : world_.TakeDepthFrames(uav_index_)) {
    images.push_back({frame.time_s, std::move(frame.depth_m), frame.X_WC, intrinsics});
    if (depth_sink_) depth_sink_(images.back());
  }
  return images;
}

nodes::PlatformHealth SimPlatform::health() const {
  const sim::MultirotorState& state = world_.true_state(uav_index_);
  nodes::PlatformHealth health;
  // A real autopilot reports its motors and power; the simulator's truth stands in for it.
  health.flying_ok = !state.crashed && !state.motors_off;
  health.camera_ok = world_.time_s() - last_image_s_ < kCameraSilence_s;
  return health;
}

void SimPlatform::Send(const control::VelocityCommand& command) {
  sim::VelocityCommand sim_command;
  sim_command.v = command.v_WB;
  sim_command.yaw_rate_rad_s = command.yaw_rate_rad_s;
  sim_command.frame = sim::CommandFrame::kWorld;
  world_.SetCommand(uav_index_, sim_command);
}

}  // namespace talon::tools
