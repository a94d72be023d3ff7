// The "events" stage of World::Step: crashes (poles, nets, other UAVs) and net contacts, each
// found by a direct dCollide between two geoms after a cheap distance test rules most pairs
// out. Pops happen earlier, in the balloon-contacts stage.
#include <ode/ode.h>

#include "sim/simulated_uav.hpp"
#include "sim/world.hpp"

namespace talon::sim {
namespace {

bool Touch(dGeomID a, dGeomID b) {
  dContactGeom contact;
  return dCollide(a, b, 1, &contact, sizeof(dContactGeom)) > 0;
}

}  // namespace

void World::Crash(SimulatedUav& slot, SimEvent::Cause cause, int balloon_id, int other_uav_index) {
  if (slot.multirotor->state().crashed) return;
  slot.multirotor->MarkCrashed();
  events_.push_back(
      {time_s(), SimEvent::Kind::kCrash, cause, slot.index, balloon_id, other_uav_index});
}

void World::StageEvents() {
  for (auto& slot : uavs_) {
    if (!slot->multirotor->state().crashed) DetectUavContacts(*slot);
  }
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    for (std::size_t j = i + 1; j < uavs_.size(); ++j) {
      Multirotor& a = *uavs_[i]->multirotor;
      Multirotor& b = *uavs_[j]->multirotor;
      if (a.state().crashed && b.state().crashed) continue;
      const double reach_m =
          0.5 * (a.params().collision_box_m.norm() + b.params().collision_box_m.norm());
      if ((a.state().p_WB - b.state().p_WB).norm() > reach_m) continue;
      if (!Touch(a.collision_box(), b.collision_box())) continue;
      Crash(*uavs_[i], SimEvent::Cause::kUav, -1, static_cast<int>(j));
      Crash(*uavs_[j], SimEvent::Cause::kUav, -1, static_cast<int>(i));
    }
  }
}

void World::DetectUavContacts(SimulatedUav& slot) {
  Multirotor& vehicle = *slot.multirotor;
  const MultirotorParams& params = vehicle.params();
  const Eigen::Vector3d p_WB = vehicle.state().p_WB;
  const double box_reach_m = 0.5 * params.collision_box_m.norm();
  for (auto& balloon : balloons_) {
    const Eigen::Vector3d base_W = balloon->p_W_base();
    const double horizontal_m = (p_WB - base_W).head<2>().norm();
    if (horizontal_m > box_reach_m + vehicle.p_B_spike_tip().norm() + balloon->spec().height_m) {
      continue;
    }
    // The airframe or the spike caught on a pole: rotors or spike tangle, the vehicle is lost.
    if (Touch(vehicle.collision_box(), balloon->pole()) ||
        Touch(vehicle.spike(), balloon->pole())) {
      Crash(slot, SimEvent::Cause::kPole, balloon->spec().id, -1);
      return;
    }
  }
  const ArenaSpec& arena = scenario_.arena;
  const double net_reach_m = box_reach_m + Arena::kNetThickness_m;
  const bool near_net = p_WB.x() < net_reach_m || p_WB.y() < net_reach_m ||
                        p_WB.x() > arena.length_m - net_reach_m ||
                        p_WB.y() > arena.width_m - net_reach_m;
  if (!near_net) return;
  for (dGeomID net : arena_->nets()) {
    if (!Touch(vehicle.collision_box(), net)) continue;
    events_.push_back(
        {time_s(), SimEvent::Kind::kNetContact, SimEvent::Cause::kNet, slot.index, -1, -1});
    Crash(slot, SimEvent::Cause::kNet, -1, -1);
    return;
  }
}

}  // namespace talon::sim
