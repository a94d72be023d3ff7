#include "nodes/mission/known_poles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace talon::nodes {

std::vector<control::PoleObstacle> KnownPoles(const KnownPolesInput& input) {
  if (input.world == nullptr || input.params == nullptr) {
    throw std::invalid_argument("KnownPoles: needs the world model and the mission's params");
  }
  const MissionParams& params = *input.params;
  const double balloon_radius_m = 0.5 * params.perception.localiser.diameter_m;
  std::vector<control::PoleObstacle> poles;
  const auto add_pole = [&](const Eigen::Vector3d& p_W_balloon, bool may_stand_bare,
                            double last_seen_s) {
    const double seen_top_z_m = p_W_balloon.z() + balloon_radius_m;
    const double top_z_m =
        may_stand_bare ? std::max(seen_top_z_m, input.ground_z_W + params.bare_pole_height_m)
                       : seen_top_z_m;
    const double drift_m =
        params.position_drift_m_sqrt_s * std::sqrt(std::max(input.now_s - last_seen_s, 0.0));
    poles.push_back({p_W_balloon.head<2>(), top_z_m, drift_m});
    // A balloon is seen where the wind has blown it; its pole stands upwind of that, and
    // once popped springs upright there. Cover the line upwind as far as a strong wind leans
    // a pole.
    if (!may_stand_bare || !input.downwind_W || !(params.pole_lean_step_m > 0.0)) return;
    for (double upwind_m = params.pole_lean_step_m; upwind_m <= params.max_pole_lean_m + 1e-9;
         upwind_m += params.pole_lean_step_m) {
      poles.push_back({p_W_balloon.head<2>() - *input.downwind_W * upwind_m, top_z_m, drift_m});
    }
  };
  const WorldModel& world = *input.world;
  const BelievedBalloon* target_belief = input.target ? world.Find(*input.target) : nullptr;
  const BelievedBalloon* approached = input.approaching ? target_belief : nullptr;
  for (const BelievedBalloon& belief : world.balloons()) {
    // The approach must come close to its own target's pole; at any other time it is an
    // obstacle like the rest (after a pop the pole stands, and springs back upright).
    if (approached && belief.id == approached->id) continue;
    // Near the target, a belief not popped is the target seen once with a range error: a
    // pole there would stop the approach's descent or turn it off its line.
    if (approached && !belief.popped &&
        (belief.p_W - approached->p_W).head<2>().norm() <= params.same_balloon_as_target_m) {
      continue;
    }
    // Clutter further off than the belief: no pole stands there. A popped one was a balloon,
    // and so, most likely, was one refuted only after the vehicle came within reach of it:
    // popped unseen (the look back never confirmed it), the depth camera sees the background
    // where it stood, and its pole stands bare.
    const bool popped_unconfirmed =
        belief.refuted && belief.closest_approach_m <= params.popped_unseen_reach_m;
    if (belief.refuted && !belief.popped && !popped_unconfirmed) continue;
    add_pole(belief.p_W, belief.popped || popped_unconfirmed, belief.last_seen_s);
  }
  // What the others saw and this UAV did not: it may have been popped unseen (by a UAV that
  // failed before it could confirm), so its pole may stand bare anywhere upwind of it. Near
  // this UAV's own target, what the others saw is that balloon, seen from elsewhere (their
  // estimates differ by metres): a pole there would stand in the way of its approach and
  // its look back.
  for (const Eigen::Vector3d& p_W_sighted : input.team_sighted_W) {
    if (world.Knows(p_W_sighted, params.same_balloon_across_uavs_m)) continue;
    if (target_belief && (target_belief->p_W - p_W_sighted).norm() <= input.claim_radius_m) {
      continue;
    }
    // A teammate saw it lately (it reports what it sees), in its own frame: no drift counted.
    add_pole(p_W_sighted, true, input.now_s);
  }
  return poles;
}

}  // namespace talon::nodes
