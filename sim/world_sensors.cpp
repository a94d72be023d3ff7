// The "sensors" stage of World::Step: cameras and depth cameras at their own rates.
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include "sim/check.hpp"
#include "sim/simulated_uav.hpp"
#include "sim/world.hpp"

namespace talon::sim {
namespace {

Eigen::Isometry3d Pose(const Eigen::Quaterniond& q_WB, const Eigen::Vector3d& p_WB) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = q_WB.toRotationMatrix();
  X_WB.translation() = p_WB;
  return X_WB;
}

// Whether sample k of a sensor at rate_hz is due by time t_s (k / rate_hz <= t_s).
bool Due(std::int64_t k, double rate_hz, double t_s, double step_s) {
  return rate_hz > 0.0 && static_cast<double>(k) / rate_hz <= t_s + 0.5 * step_s;
}

bool InDropout(const FaultSpec& faults, int uav_index, const std::string& camera, double t_s) {
  for (const FaultSpec::CameraDropout& dropout : faults.camera_dropouts) {
    if (dropout.uav_index == uav_index && dropout.camera == camera && t_s >= dropout.start_s &&
        t_s < dropout.start_s + dropout.duration_s) {
      return true;
    }
  }
  return false;
}

}  // namespace

SceneView World::MakeSceneView() const {
  SceneView scene;
  scene.arena = scenario_.arena;
  scene.distractors = scenario_.distractors;
  scene.lighting = scenario_.lighting;
  for (const auto& balloon : balloons_) {
    scene.balloons.push_back({balloon->p_WT(), balloon->spec().radius_m(), balloon->spec().colour,
                              balloon->popped(), balloon->p_W_base(), balloon->p_W_pole_top(),
                              balloon->spec().pole_radius_m});
  }
  for (const auto& slot : uavs_) {
    scene.uavs.push_back({slot->multirotor->X_WB(), slot->multirotor->params().collision_box_m});
  }
  return scene;
}

CameraFrame World::Render(SimulatedUav& slot, int camera_index, const SceneView& scene) {
  const CameraSpec& spec = slot.spec.cameras[camera_index];
  const MultirotorState& truth = slot.multirotor->state();
  CameraFrame frame;
  frame.time_s = time_s();
  frame.uav_index = slot.index;
  frame.camera_index = camera_index;
  frame.camera_name = spec.name;
  frame.X_WC_true = spec.X_WC(slot.multirotor->X_WB());
  const EstimatedState estimate = slot.estimator.EstimateAt(frame.time_s);
  frame.X_WC = spec.X_WC(Pose(estimate.q_WB, estimate.p_WB));
  // The camera turns with the body unless the gimbal holds it, and moves with the body's
  // point it is mounted on; its true motion during the exposure blurs the image.
  const Eigen::Vector3d w_WB_W = truth.q_WB * truth.w_WB_B;
  const Eigen::Vector3d w_WC_W = spec.stabilised ? Eigen::Vector3d(0, 0, w_WB_W.z()) : w_WB_W;
  const Eigen::Vector3d v_WC_W =
      truth.v_WB + w_WB_W.cross(frame.X_WC_true.translation() - truth.p_WB);
  const Eigen::Matrix3d R_CW = frame.X_WC_true.linear().transpose();
  CameraRenderer& renderer = *slot.renderers[camera_index];
  renderer.Render(frame.X_WC_true, scene, slot.index, {R_CW * w_WC_W, R_CW * v_WC_W}, frame.time_s,
                  frame.image);
  frame.exposure_s = renderer.last_exposure_s();
  frame.gain = renderer.last_gain();
  return frame;
}

const perception::PinholeCamera& World::camera_model(int uav_index, int camera_index) const {
  const SimulatedUav& slot = uav(uav_index);
  TALON_SIM_CHECK(camera_index >= 0 && camera_index < static_cast<int>(slot.renderers.size()));
  return slot.renderers[camera_index]->camera();
}

CameraFrame World::RenderCamera(int uav_index, int camera_index) {
  SimulatedUav& slot = uav(uav_index);
  TALON_SIM_CHECK(camera_index >= 0 && camera_index < static_cast<int>(slot.spec.cameras.size()));
  return Render(slot, camera_index, MakeSceneView());
}

void World::StageSensors() {
  if (!sensors_enabled_) return;
  const double t = time_s();
  std::optional<SceneView> scene;
  for (auto& slot : uavs_) {
    for (std::size_t c = 0; c < slot->spec.cameras.size(); ++c) {
      const CameraSpec& spec = slot->spec.cameras[c];
      if (!Due(slot->next_frame_[c], spec.rate_hz, t, scenario_.step_s)) continue;
      ++slot->next_frame_[c];
      if (!slot->streaming[c]) continue;
      if (InDropout(scenario_.faults, slot->index, spec.name, t)) continue;
      // A frame lost on its way is not rendered: nothing would see it, and the exposure
      // control only misses one of its many updates.
      if (std::uniform_real_distribution<double>(0.0, 1.0)(slot->frame_loss[c]) <
          spec.drop_probability) {
        continue;
      }
      if (!scene) scene = MakeSceneView();
      slot->pending_frames.push_back(
          {t + spec.latency_s, Render(*slot, static_cast<int>(c), *scene)});
    }
    DeliverFrames(*slot, t);
    if (slot->depth_renderer &&
        Due(slot->next_depth_, slot->spec.depth.rate_hz, t, scenario_.step_s)) {
      ++slot->next_depth_;
      if (!scene) scene = MakeSceneView();
      slot->depth_in_flight.push_back(RenderDepthFrame(*slot, *scene));
    }
    DeliverDepthFrames(*slot);
  }
}

DepthFrame World::RenderDepthFrame(SimulatedUav& slot, const SceneView& scene) {
  // Registered to the colour camera: its optical centre and axes at the exposure.
  const CameraSpec& colour = slot.spec.cameras[slot.depth_camera_];
  DepthFrame frame;
  frame.time_s = time_s();
  const EstimatedState estimate = slot.estimator.EstimateAt(frame.time_s);
  frame.uav_index = slot.index;
  frame.X_WC_true = colour.X_WC(slot.multirotor->X_WB());
  frame.X_WC = colour.X_WC(Pose(estimate.q_WB, estimate.p_WB));
  slot.depth_renderer->Render(frame.X_WC_true, scene, slot.index, frame.depth_m);
  return frame;
}

void World::DeliverDepthFrames(SimulatedUav& slot) {
  const double t = time_s() + 0.5 * scenario_.step_s;
  while (!slot.depth_in_flight.empty() &&
         slot.depth_in_flight.front().time_s + slot.spec.depth.latency_s <= t) {
    slot.depth_frames.push_back(std::move(slot.depth_in_flight.front()));
    slot.depth_in_flight.pop_front();
    if (static_cast<int>(slot.depth_frames.size()) > kMaxQueuedFrames) {
      slot.depth_frames.pop_front();
    }
  }
}

void World::DeliverFrames(SimulatedUav& slot, double t_s) {
  // In exposure order; a camera with a shorter latency may overtake another's frame.
  for (auto it = slot.pending_frames.begin(); it != slot.pending_frames.end();) {
    if (it->deliver_s > t_s + 0.5 * scenario_.step_s) {
      ++it;
      continue;
    }
    slot.frames.push_back(std::move(it->frame));
    if (static_cast<int>(slot.frames.size()) > kMaxQueuedFrames) slot.frames.pop_front();
    it = slot.pending_frames.erase(it);
  }
}

bool World::has_depth_camera(int uav_index) const {
  return uav(uav_index).depth_renderer != nullptr;
}

const perception::PinholeCamera& World::depth_camera_model(int uav_index) const {
  const SimulatedUav& slot = uav(uav_index);
  if (!slot.depth_renderer) {
    throw std::logic_error("UAV " + std::to_string(uav_index) + " has no depth camera");
  }
  return slot.depth_renderer->camera();
}

DepthFrame World::RenderDepth(int uav_index) {
  SimulatedUav& slot = uav(uav_index);
  if (!slot.depth_renderer) {
    throw std::logic_error("UAV " + std::to_string(uav_index) + " has no depth camera");
  }
  return RenderDepthFrame(slot, MakeSceneView());
}

}  // namespace talon::sim
