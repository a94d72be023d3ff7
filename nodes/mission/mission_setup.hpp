#pragma once

#include <Eigen/Core>

#include "control/geometry/convex_polygon.hpp"

namespace talon::nodes {

/// What a team knows before the flight, from the competition's rules and the arena's survey:
/// the nets, the take-off point, the time allowed and how many balloons there are. Nothing in
/// it is measured during the trial.
struct MissionSetup {
  control::ConvexPolygon arena = control::ConvexPolygon::Box({0.0, 0.0}, {100.0, 40.0});
  double arena_height_m = 20.0;
  Eigen::Vector3d p_W_home = Eigen::Vector3d(7.0, 20.0, 0.0);
  double time_limit_s = 900.0;
  int balloons_expected = 5;
  /// The search area is the arena less this margin from the nets.
  double search_margin_m = 5.0;
  /// The geofence keeps the UAV this far inside the nets.
  double fence_margin_m = 1.5;
  /// The rules stand balloons inside the nets, centred 2 m or more up on poles. A sighting
  /// lower than balloon_min_height_m (half a metre of range error below the lowest balloon),
  /// or further than balloon_outside_m beyond the nets, is clutter in the balloons' colour (a
  /// ball on the ground, one behind the nets) or a range too poor to fly to.
  /// Heights are taken above ground_z_W, the ground as the vehicle's own estimate places it
  /// (see MissionContext::ground_z_W): GNSS height is off by a metre or two, as much as the
  /// margin, so the estimate's z alone would call a low balloon clutter.
  double balloon_min_height_m = 1.5;
  double balloon_outside_m = 1.0;
  /// The body origin's height above the ground while the vehicle stands on its gear in the
  /// take-off zone: the first pose's estimated height less this is where the estimate puts
  /// the ground.
  double takeoff_height_m = 0.3;
  /// A first pose whose estimated height is further than this from takeoff_height_m above
  /// home is not of a vehicle standing at home (a mission started in the air): the ground is
  /// then taken at home's height.
  double takeoff_height_tolerance_m = 2.0;

  /// Whether the rules allow a balloon at p_W, the ground being at height ground_z_W.
  bool MayHoldBalloon(const Eigen::Vector3d& p_W, double ground_z_W) const {
    return p_W.z() - ground_z_W >= balloon_min_height_m &&
           arena.Contains(p_W.head<2>(), balloon_outside_m);
  }

  /// Throws std::invalid_argument naming the field when a value is out of range.
  void Validate() const;
};

}  // namespace talon::nodes
