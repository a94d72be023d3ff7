#pragma once

#include <functional>

#include "nodes/platform/platform.hpp"
#include "sim/world.hpp"

namespace talon::tools {

/// nodes::Platform on a simulated UAV: the mission sees the world's estimated state, the
/// forward camera's images and the depth camera's, each with its exposure time and believed
/// pose (never the pose it was rendered from), and its commands go to the UAV's autopilot. Ground
/// truth for traces and scoring is read from the World directly, never through here.
class SimPlatform : public nodes::Platform {
 public:
  /// The forward camera is the UAV's camera 0. Throws std::out_of_range on a bad index.
  SimPlatform(sim::World& world, int uav_index);

  const nodes::PlatformDescription& description() const override { return description_; }
  double time_s() const override { return world_.time_s(); }
  nodes::PoseEstimate pose() const override;
  std::vector<nodes::CameraImage> TakeCameraImages() override;
  std::vector<nodes::DepthImage> TakeDepthImages() override;
  nodes::PlatformHealth health() const override;
  void Send(const control::VelocityCommand& command) override;

  /// Called with every forward-camera image handed to the mission (for --video, the trace's
  /// frames).
  void OnImage(std::function<void(const nodes::CameraImage&)> sink) {
    image_sink_ = std::move(sink);
  }
  /// Called with every depth image handed to the mission (for the trace's frames).
  void OnDepthImage(std::function<void(const nodes::DepthImage&)> sink) {
    depth_sink_ = std::move(sink);
  }

 private:
  sim::World& world_;
  int uav_index_;
  nodes::PlatformDescription description_;
  double last_image_s_ = 0.0;
  std::function<void(const nodes::CameraImage&)> image_sink_;
  std::function<void(const nodes::DepthImage&)> depth_sink_;
};

}  // namespace talon::tools
