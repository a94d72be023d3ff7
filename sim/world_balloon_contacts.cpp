// The "balloon contacts" stage of World::Step: a spike's tip closing on a balloon fast
// enough pops it; anything else of a UAV that touches a balloon (the shaft, the airframe, a
// tip too slow) pushes it on its pole through an ODE contact joint, and is pushed back.
#include <ode/ode.h>

#include "sim/simulated_uav.hpp"
#include "sim/world.hpp"

namespace talon::sim {
namespace {

constexpr int kMaxBalloonContacts = 4;

Eigen::Vector3d ToEigen(const dReal* v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d PointVelocity_W(dBodyID body, const Eigen::Vector3d& p_W) {
  dVector3 v;
  dBodyGetPointVel(body, p_W.x(), p_W.y(), p_W.z(), v);
  return ToEigen(v);
}

}  // namespace

bool World::TipPops(const Multirotor& vehicle, const Balloon& balloon) const {
  dContactGeom contact;
  if (dCollide(vehicle.spike_tip(), balloon.sphere(), 1, &contact, sizeof(dContactGeom)) == 0) {
    return false;
  }
  const Eigen::Vector3d p_W_tip = vehicle.X_WB() * vehicle.p_B_spike_tip();
  const Eigen::Vector3d inward_W = (balloon.p_WT() - p_W_tip).normalized();
  const Eigen::Vector3d p_W_contact = ToEigen(contact.pos);
  const Eigen::Vector3d v_closing_W =
      PointVelocity_W(vehicle.body(), p_W_tip) - PointVelocity_W(balloon.body(), p_W_contact);
  return v_closing_W.dot(inward_W) >= balloon.spec().pop_speed_m_s;
}

void World::StageBalloonContacts() {
  for (auto& slot : uavs_) {
    Multirotor& vehicle = *slot->multirotor;
    if (vehicle.state().crashed) continue;
    const Eigen::Vector3d p_WB = vehicle.state().p_WB;
    const double reach_m = 0.5 * vehicle.params().collision_box_m.norm() +
                           vehicle.p_B_spike_tip().norm() + vehicle.params().spike_tip_radius_m;
    for (auto& balloon : balloons_) {
      if (balloon->popped()) continue;
      if ((balloon->p_WT() - p_WB).norm() > reach_m + balloon->spec().radius_m()) continue;
      const bool sharp = time_s() >= slot->spike_blunt_until_s;
      if (sharp && TipPops(vehicle, *balloon)) {
        if (slot->spike_misses_left == 0) {
          balloon->Pop();
          events_.push_back({time_s(), SimEvent::Kind::kPop, SimEvent::Cause::kNone, slot->index,
                             balloon->spec().id, -1});
          continue;
        }
        --slot->spike_misses_left;
        slot->spike_blunt_until_s = time_s() + slot->spike_blunt_s;
        events_.push_back({time_s(), SimEvent::Kind::kSpikeMiss, SimEvent::Cause::kNone,
                           slot->index, balloon->spec().id, -1});
      }
      for (dGeomID part : {vehicle.spike_tip(), vehicle.spike(), vehicle.collision_box()}) {
        // A taut latex skin: slippery and springy, not a rigid wall.
        AttachContacts(part, balloon->sphere(), kMaxBalloonContacts, {0.2, 0.2, 1e-3},
                       vehicle.body(), balloon->body());
      }
    }
  }
}

}  // namespace talon::sim
