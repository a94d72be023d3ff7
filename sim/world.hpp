#pragma once

#include <ode/ode.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "perception/camera/pinhole_camera.hpp"
#include "sim/arena.hpp"
#include "sim/balloon.hpp"
#include "sim/camera_frame.hpp"
#include "sim/depth_frame.hpp"
#include "sim/estimated_state.hpp"
#include "sim/ground_truth.hpp"
#include "sim/multirotor.hpp"
#include "sim/scenario.hpp"
#include "sim/scene_view.hpp"
#include "sim/sim_event.hpp"
#include "sim/state_estimator.hpp"
#include "sim/velocity_command.hpp"
#include "sim/wind_field.hpp"

namespace talon::sim {

struct SimulatedUav;

/// The simulated world of one run, built from a Scenario: the arena, wind, balloons and
/// UAVs in one ODE world, advanced by Step() at the scenario's fixed step with dWorldStep
/// (never dWorldQuickStep: its randomised ordering breaks reproducibility). Each step runs
/// named stages in a fixed order:
///   faults -> control -> wind -> forces -> ground contacts -> balloon contacts (pops) ->
///   integrate -> read state -> events (crashes) -> estimate -> sensors.
/// The same Scenario (and seed) gives the same run, bit for bit. Not thread-safe; several
/// worlds may run on several threads, each with its own ODE state.
class World {
 public:
  explicit World(const Scenario& scenario);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Advances the world by one fixed step.
  void Step();
  /// Advances by the whole number of steps nearest to duration_s.
  void StepFor(double duration_s);

  double time_s() const { return static_cast<double>(step_count_) * scenario_.step_s; }
  std::int64_t step_count() const { return step_count_; }
  double step_s() const { return scenario_.step_s; }
  bool TimeLimitReached() const { return time_s() >= scenario_.time_limit_s - 1e-9; }
  const Scenario& scenario() const { return scenario_; }
  int uav_count() const { return static_cast<int>(uavs_.size()); }
  int balloon_count() const { return static_cast<int>(balloons_.size()); }

  /// What a mission may use.
  /// The command a UAV's autopilot follows from the next step on (held until replaced). On
  /// the ground the motors idle until the command climbs faster than 0.2 m/s.
  void SetCommand(int uav_index, const VelocityCommand& command);
  /// The latest pose estimate the UAV's navigation has delivered: published at the
  /// estimator's rate_hz, arriving latency_s after the instant it describes (its time_s).
  const EstimatedState& estimated_state(int uav_index) const;
  /// Camera frames delivered since the last call, oldest first (at most kMaxQueuedFrames per
  /// UAV are kept; older ones are dropped). A frame is stamped with its exposure's time and
  /// delivered its camera's latency_s later, unless lost on the way (drop_probability).
  std::vector<CameraFrame> TakeCameraFrames(int uav_index);
  /// Depth frames delivered since the last call (each its latency after its exposure), oldest
  /// first (at most kMaxQueuedFrames per UAV are kept; older ones are dropped).
  std::vector<DepthFrame> TakeDepthFrames(int uav_index);
  /// The calibrated model of a UAV's camera, lens distortion included: the intrinsics
  /// perception should use.
  const perception::PinholeCamera& camera_model(int uav_index, int camera_index) const;
  /// Whether the UAV has a depth camera, and its model (an ideal pinhole registered to the
  /// colour camera DepthCameraSpec::camera names); the model throws std::logic_error without.
  bool has_depth_camera(int uav_index) const;
  const perception::PinholeCamera& depth_camera_model(int uav_index) const;
  /// Every event so far (pops, crashes, net contacts, failures), in time order.
  const std::vector<SimEvent>& events() const { return events_; }

  /// What only traces, tests and scoring may use.
  GroundTruth ground_truth() const;
  const MultirotorState& true_state(int uav_index) const;
  const Multirotor& multirotor(int uav_index) const;
  /// The UAV's sensors and navigation filter (flight_estimate() is what its autopilot uses).
  const StateEstimator& navigation(int uav_index) const;
  const Balloon& balloon(int balloon_index) const { return *balloons_.at(balloon_index); }
  const WindField& wind() const { return wind_; }
  /// Renders a UAV's camera now, whatever its schedule, latency or losses (for `talon snapshot`).
  CameraFrame RenderCamera(int uav_index, int camera_index);
  /// Renders a UAV's depth camera now, whatever its schedule (benchmarks, tools).
  DepthFrame RenderDepth(int uav_index);
  /// A camera whose frames nothing reads may stop streaming (a payload computer does not run
  /// a camera it does not use): it is then neither rendered nor delivered. All stream at first.
  void SetCameraStreaming(int uav_index, int camera_index, bool streaming);
  /// Physics-only runs (benchmarks, long batch runs) may switch the cameras and depth off.
  void SetSensorsEnabled(bool enabled) { sensors_enabled_ = enabled; }

  static constexpr int kMaxQueuedFrames = 8;

 private:
  void StageFaults();
  void StageControl();
  void StageForces();
  void StageGroundContacts();
  void StageBalloonContacts();
  /// A soft contact's friction and ODE softness.
  struct ContactSurface {
    double mu = 0.0;
    double soft_erp = 0.2;
    double soft_cfm = 1e-4;
  };
  static constexpr int kMaxContacts = 8;
  /// Collides geoms a and b and joins their bodies (nullptr: the static world) by a soft
  /// contact joint per contact point, for the next dWorldStep. Returns the contact count.
  int AttachContacts(dGeomID a, dGeomID b, int max_contacts, const ContactSurface& surface,
                     dBodyID body_a, dBodyID body_b);
  /// Whether the vehicle's spike tip touches the balloon closing faster than its pop speed.
  bool TipPops(const Multirotor& vehicle, const Balloon& balloon) const;
  void StageIntegrate();
  void StageEvents();
  void StageEstimate();
  void StageSensors();
  void DetectUavContacts(SimulatedUav& uav);
  void Crash(SimulatedUav& uav, SimEvent::Cause cause, int balloon_id, int other_uav_index);
  SceneView MakeSceneView() const;
  CameraFrame Render(SimulatedUav& uav, int camera_index, const SceneView& scene);
  DepthFrame RenderDepthFrame(SimulatedUav& uav, const SceneView& scene);
  void DeliverDepthFrames(SimulatedUav& uav);
  /// Moves the frames whose latency has passed by t_s to the UAV's queue.
  void DeliverFrames(SimulatedUav& uav, double t_s);
  SimulatedUav& uav(int uav_index);
  const SimulatedUav& uav(int uav_index) const;

  Scenario scenario_;
  dWorldID world_ = nullptr;
  /// This world's own ODE job scheduler: ODE's default one is shared by all worlds and is
  /// not safe when worlds step on different threads.
  dThreadingImplementationID threading_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  std::unique_ptr<Arena> arena_;
  WindField wind_;
  std::vector<std::unique_ptr<Balloon>> balloons_;
  std::vector<std::unique_ptr<SimulatedUav>> uavs_;
  std::vector<SimEvent> events_;
  std::int64_t step_count_ = 0;
  bool sensors_enabled_ = true;
};

}  // namespace talon::sim
