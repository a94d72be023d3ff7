#pragma once

#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "sim/autopilot.hpp"
#include "sim/camera_frame.hpp"
#include "sim/camera_renderer.hpp"
#include "sim/depth_frame.hpp"
#include "sim/depth_renderer.hpp"
#include "sim/multirotor.hpp"
#include "sim/state_estimator.hpp"
#include "sim/uav_spec.hpp"
#include "sim/velocity_command.hpp"

namespace talon::sim {

/// Everything the World keeps for one UAV: its physics, autopilot, estimator, command and
/// sensors with their schedules and queues. Internal to World (see world.hpp for the API).
struct SimulatedUav {
  SimulatedUav(dWorldID world, const UavSpec& spec, int index, const ArenaSpec& arena,
               std::uint64_t scenario_seed);

  UavSpec spec;
  int index = 0;
  std::unique_ptr<Multirotor> multirotor;
  Autopilot autopilot;
  StateEstimator estimator;
  VelocityCommand command;
  std::vector<std::unique_ptr<CameraRenderer>> renderers;
  /// Index of the next frame due per camera: frame k is due at k / rate_hz.
  std::vector<std::int64_t> next_frame_;
  /// Per camera: whether it is rendered and delivered (World::SetCameraStreaming).
  std::vector<char> streaming;
  std::int64_t next_depth_ = 0;
  /// The colour camera the depth camera is registered to (-1: no depth camera).
  int depth_camera_ = -1;
  std::unique_ptr<DepthRenderer> depth_renderer;
  /// Frames exposed but not yet delivered (the camera's latency), in exposure order, with
  /// the time each becomes available.
  struct PendingFrame {
    double deliver_s = 0.0;
    CameraFrame frame;
  };
  std::deque<PendingFrame> pending_frames;
  /// Per camera: draws which frames are lost on the way.
  std::vector<std::mt19937_64> frame_loss;
  std::deque<CameraFrame> frames;
  /// Depth frames exposed and not yet delivered (latency), and delivered ones not yet taken.
  std::deque<DepthFrame> depth_in_flight;
  std::deque<DepthFrame> depth_frames;
  bool failed = false;
  /// Tip touches still to glance off (the spike-miss fault), and until when it is blunt.
  int spike_misses_left = 0;
  double spike_blunt_until_s = -1.0;
  double spike_blunt_s = 0.0;
  /// Whether the vehicle's box touched the ground in the last step.
  bool on_ground = false;
};

}  // namespace talon::sim
