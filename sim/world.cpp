#include "sim/world.hpp"

#include <cmath>
#include <mutex>
#include <stdexcept>

#include "sim/check.hpp"
#include "sim/seeding.hpp"
#include "sim/simulated_uav.hpp"

namespace talon::sim {
namespace {

constexpr double kGravity_m_s2 = 9.81;
constexpr int kMaxGroundContacts = 4;
constexpr double kTakeOffClimb_m_s = 0.2;

void InitialiseOde() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

// ODE keeps collision scratch data per thread: a thread must allocate it before its first
// dCollide, so worlds can be built on one thread and stepped on others.
void PrepareOdeForThisThread() {
  thread_local bool prepared = false;
  if (prepared) return;
  dAllocateODEDataForThread(dAllocateMaskAll);
  prepared = true;
}

std::string UavNoiseName(int index, const char* source) {
  return "uav" + std::to_string(index) + "/" + source;
}

}  // namespace

SimulatedUav::SimulatedUav(dWorldID world, const UavSpec& uav_spec, int uav_index,
                           const ArenaSpec& arena, std::uint64_t scenario_seed)
    : spec(uav_spec),
      index(uav_index),
      multirotor(std::make_unique<Multirotor>(
          world, uav_spec.multirotor, uav_spec.p_WB, uav_spec.yaw_rad,
          uav_spec.p_WB.z() > 0.5 * uav_spec.multirotor.collision_box_m.z() + 0.05)),
      autopilot(uav_spec.multirotor, uav_spec.autopilot),
      estimator(uav_spec.estimator, MakeNoiseSource(scenario_seed, UavNoiseName(uav_index, "gnss")),
                MakeNoiseSource(scenario_seed, UavNoiseName(uav_index, "imu"))),
      next_frame_(uav_spec.cameras.size(), 0),
      streaming(uav_spec.cameras.size(), 1) {
  for (std::size_t c = 0; c < uav_spec.cameras.size(); ++c) {
    const std::string name = "camera/" + uav_spec.cameras[c].name;
    renderers.push_back(std::make_unique<CameraRenderer>(
        uav_spec.cameras[c], arena, scenario_seed,
        MakeNoiseSource(scenario_seed, UavNoiseName(uav_index, name.c_str()))));
    frame_loss.push_back(
        MakeNoiseSource(scenario_seed, UavNoiseName(uav_index, (name + "/loss").c_str())));
    if (uav_spec.depth.enabled && uav_spec.cameras[c].name == uav_spec.depth.camera) {
      depth_camera_ = static_cast<int>(c);
    }
  }
  if (depth_camera_ >= 0) {
    depth_renderer = std::make_unique<DepthRenderer>(
        uav_spec.depth, arena, MakeNoiseSource(scenario_seed, UavNoiseName(uav_index, "depth")));
  }
}

World::World(const Scenario& scenario)
    : scenario_(scenario), wind_(scenario.wind, MakeNoiseSource(scenario.seed, "wind")) {
  TALON_SIM_CHECK(scenario.step_s > 0.0 && scenario.step_s <= 0.01);
  InitialiseOde();
  PrepareOdeForThisThread();
  world_ = dWorldCreate();
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
  dWorldSetGravity(world_, 0, 0, -kGravity_m_s2);
  dWorldSetContactSurfaceLayer(world_, 0.001);
  contacts_ = dJointGroupCreate(0);
  arena_ = std::make_unique<Arena>(scenario.arena);
  for (const BalloonSpec& spec : scenario.balloons) {
    balloons_.push_back(std::make_unique<Balloon>(world_, spec, scenario.step_s));
  }
  for (std::size_t i = 0; i < scenario.uavs.size(); ++i) {
    uavs_.push_back(std::make_unique<SimulatedUav>(world_, scenario.uavs[i], static_cast<int>(i),
                                                   scenario.arena, scenario.seed));
  }
  for (const FaultSpec::SpikeMisses& misses : scenario.faults.spike_misses) {
    uav(misses.uav_index).spike_misses_left += misses.count;
    uav(misses.uav_index).spike_blunt_s = misses.blunt_s;
  }
  StageEstimate();
  for (auto& slot : uavs_)
    slot->autopilot.Reset(slot->estimator.flight_estimate());
}

World::~World() {
  // Geoms first (their owners), then joints and bodies with the world.
  uavs_.clear();
  balloons_.clear();
  arena_.reset();
  dJointGroupDestroy(contacts_);
  dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  dWorldDestroy(world_);
  dThreadingFreeImplementation(threading_);
}

SimulatedUav& World::uav(int uav_index) {
  TALON_SIM_CHECK(uav_index >= 0 && uav_index < uav_count());
  return *uavs_[uav_index];
}

const SimulatedUav& World::uav(int uav_index) const {
  TALON_SIM_CHECK(uav_index >= 0 && uav_index < uav_count());
  return *uavs_[uav_index];
}

void World::Step() {
  PrepareOdeForThisThread();
  StageFaults();
  StageControl();
  wind_.Step(scenario_.step_s);
  StageForces();
  StageGroundContacts();
  StageBalloonContacts();
  StageIntegrate();
  StageEvents();
  StageEstimate();
  StageSensors();
}

void World::StepFor(double duration_s) {
  const auto steps = static_cast<std::int64_t>(std::llround(duration_s / scenario_.step_s));
  for (std::int64_t i = 0; i < steps; ++i)
    Step();
}

void World::SetCommand(int uav_index, const VelocityCommand& command) {
  TALON_SIM_CHECK(command.v.allFinite() && std::isfinite(command.yaw_rate_rad_s));
  uav(uav_index).command = command;
}

void World::SetCameraStreaming(int uav_index, int camera_index, bool streaming) {
  uav(uav_index).streaming.at(static_cast<std::size_t>(camera_index)) = streaming ? 1 : 0;
}

const EstimatedState& World::estimated_state(int uav_index) const {
  return uav(uav_index).estimator.estimate();
}

const MultirotorState& World::true_state(int uav_index) const {
  return uav(uav_index).multirotor->state();
}

const Multirotor& World::multirotor(int uav_index) const {
  return *uav(uav_index).multirotor;
}

const StateEstimator& World::navigation(int uav_index) const {
  return uav(uav_index).estimator;
}

std::vector<CameraFrame> World::TakeCameraFrames(int uav_index) {
  std::deque<CameraFrame>& queue = uav(uav_index).frames;
  std::vector<CameraFrame> frames(std::make_move_iterator(queue.begin()),
                                  std::make_move_iterator(queue.end()));
  queue.clear();
  return frames;
}

std::vector<DepthFrame> World::TakeDepthFrames(int uav_index) {
  std::deque<DepthFrame>& queue = uav(uav_index).depth_frames;
  std::vector<DepthFrame> frames(std::make_move_iterator(queue.begin()),
                                 std::make_move_iterator(queue.end()));
  queue.clear();
  return frames;
}

void World::StageFaults() {
  const double t = time_s();
  const double half_step = 0.5 * scenario_.step_s;
  for (const FaultSpec::UavFailure& failure : scenario_.faults.uav_failures) {
    SimulatedUav& target = uav(failure.uav_index);
    if (!target.failed && t >= failure.time_s - half_step) {
      target.failed = true;
      target.multirotor->CutMotors();
      events_.push_back(
          {t, SimEvent::Kind::kUavFailure, SimEvent::Cause::kNone, target.index, -1, -1});
    }
  }
  for (const FaultSpec::GnssDegradation& fault : scenario_.faults.gnss_degradations) {
    if (std::abs(t - fault.start_s) < half_step) {
      uav(fault.uav_index).estimator.SetGnssNoiseScale(fault.noise_scale);
    }
  }
}

void World::StageControl() {
  for (auto& slot : uavs_) {
    if (slot->multirotor->state().motors_off) continue;
    // A landed vehicle idles until asked to climb, as DJI's does: it neither skates in the
    // wind on a near-hover thrust nor winds up its integrators against the ground.
    if (slot->on_ground && slot->command.v.z() < kTakeOffClimb_m_s) {
      slot->multirotor->SetRotorSpeedCommands(
          std::vector<double>(slot->multirotor->params().rotor_count, 0.0));
      slot->autopilot.Reset(slot->estimator.flight_estimate());
      continue;
    }
    // The loops close on the navigation filter's estimate: its errors move the vehicle.
    slot->multirotor->SetRotorSpeedCommands(
        slot->autopilot.Update(slot->estimator.flight_estimate(), slot->command, scenario_.step_s));
  }
}

void World::StageForces() {
  const Eigen::Vector3d v_wind_W = wind_.v_W();
  const double rho = scenario_.wind.air_density_kgpm3;
  for (auto& slot : uavs_)
    slot->multirotor->ApplyForces(v_wind_W, rho, scenario_.step_s);
  for (auto& balloon : balloons_)
    balloon->ApplyForces(v_wind_W, rho);
}

void World::StageGroundContacts() {
  for (auto& slot : uavs_) {
    Multirotor& vehicle = *slot->multirotor;
    slot->on_ground = false;
    // The box cannot touch the plane if its centre is higher than its half-diagonal.
    if (vehicle.state().p_WB.z() > 0.5 * vehicle.params().collision_box_m.norm() + 0.05) {
      continue;
    }
    const int count = AttachContacts(vehicle.collision_box(), arena_->ground(), kMaxGroundContacts,
                                     {0.8, 0.2, 1e-4}, vehicle.body(), nullptr);
    if (count == 0) continue;
    slot->on_ground = true;
    const double v_down_m_s = -vehicle.state().v_WB.z();
    if (!vehicle.state().crashed && v_down_m_s > vehicle.params().max_landing_speed_m_s) {
      Crash(*slot, SimEvent::Cause::kGround, -1, -1);
    }
  }
}

int World::AttachContacts(dGeomID a, dGeomID b, int max_contacts, const ContactSurface& surface,
                          dBodyID body_a, dBodyID body_b) {
  TALON_SIM_CHECK(max_contacts > 0 && max_contacts <= kMaxContacts);
  dContact contact[kMaxContacts];
  const int count = dCollide(a, b, max_contacts, &contact[0].geom, sizeof(dContact));
  for (int i = 0; i < count; ++i) {
    contact[i].surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
    contact[i].surface.mu = surface.mu;
    contact[i].surface.soft_erp = surface.soft_erp;
    contact[i].surface.soft_cfm = surface.soft_cfm;
    dJointAttach(dJointCreateContact(world_, contacts_, &contact[i]), body_a, body_b);
  }
  return count;
}

void World::StageIntegrate() {
  dWorldStep(world_, scenario_.step_s);
  dJointGroupEmpty(contacts_);
  ++step_count_;
  for (auto& slot : uavs_)
    slot->multirotor->ReadState();
}

void World::StageEstimate() {
  for (auto& slot : uavs_)
    slot->estimator.Update(slot->multirotor->state(), time_s());
}

GroundTruth World::ground_truth() const {
  GroundTruth truth;
  truth.time_s = time_s();
  truth.v_wind_W = wind_.v_W();
  for (const auto& slot : uavs_) {
    const MultirotorState& state = slot->multirotor->state();
    truth.uavs.push_back(
        {slot->spec.name, state.p_WB, state.v_WB, state.q_WB, state.crashed, state.motors_off});
  }
  for (const auto& balloon : balloons_) {
    truth.balloons.push_back({balloon->spec().id, balloon->p_WT(), balloon->spec().diameter_m,
                              balloon->spec().colour, balloon->popped()});
  }
  return truth;
}

}  // namespace talon::sim
