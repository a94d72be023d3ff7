#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "control/safety/pole_clearance.hpp"
#include "nodes/mission/mission_params.hpp"
#include "nodes/world_model/world_model.hpp"

namespace talon::nodes {

/// What the pole clearance filter keeps the vehicle from: the poles of the balloons it
/// believes in, and of those only teammates saw.
struct KnownPolesInput {
  const WorldModel* world = nullptr;
  /// max_pole_lean_m, pole_lean_step_m, bare_pole_height_m, same_balloon_across_uavs_m,
  /// same_balloon_as_target_m, position_drift_m_sqrt_s and the balloon's size
  /// (perception.localiser.diameter_m).
  const MissionParams* params = nullptr;
  /// Mission time, for how long ago each pole's balloon was last seen.
  double now_s = 0.0;
  /// The ground's height in the estimate's frame (MissionContext::ground_z_W), under a bare
  /// pole's full height.
  double ground_z_W = 0.0;
  /// The target the leaves work on, and whether an approach flies at it this tick.
  std::optional<int> target;
  bool approaching = false;
  std::optional<Eigen::Vector2d> downwind_W;
  /// Teammates' sightings (empty alone), and within what distance of its own target one is
  /// that target.
  std::vector<Eigen::Vector3d> team_sighted_W;
  double claim_radius_m = 0.0;
};

/// Throws std::invalid_argument without world or params.
std::vector<control::PoleObstacle> KnownPoles(const KnownPolesInput& input);

}  // namespace talon::nodes
