#pragma once

#include <Eigen/Core>
#include <optional>

#include "control/geometry/convex_polygon.hpp"
#include "control/search/path.hpp"
#include "control/search/path_follower.hpp"
#include "control/search/search_camera.hpp"

namespace talon::control {

/// One UAV's search of an arena, planned and measured: the arena less a margin from the
/// nets, a lawn-mower over it with the camera's lane spacing, and the figures a mission
/// planner wants (path length, expected time, covered share). `talon plan` prints this;
/// a mission's search leaf builds its PathFollower from `path`.
struct SearchPlan {
  struct Request {
    ConvexPolygon arena = ConvexPolygon::Box({0.0, 0.0}, {100.0, 40.0});
    double margin_m = 5.0;  ///< From the nets: MBZIRC's 100 x 40 m leaves 90 x 30 m.
    /// Lane ends may reach past the search area toward the nets (slanted edges), but never
    /// closer than this to them.
    double clearance_m = 2.0;
    double altitude_m = 4.0;
    double z_min_m = 0.5;  ///< Geofence band the altitude must lie in.
    double z_max_m = 20.0;
    SearchCamera camera;
    PathFollower::Params follower;
    std::optional<double> lane_direction_rad;
    std::optional<Eigen::Vector2d> p_W_start;
    double coverage_cell_m = 0.25;
  };

  /// Throws std::invalid_argument, saying what is wrong, on any invalid part of the request
  /// (altitude outside the band, a margin that leaves nothing, a camera out of range, ...).
  static SearchPlan Make(const Request& request);

  ConvexPolygon search_area = ConvexPolygon::Box({0.0, 0.0}, {1.0, 1.0});
  Path path;
  double swath_width_m = 0.0;
  double lane_spacing_m = 0.0;  ///< Flown, at most the camera's.
  int lane_count = 0;
  /// Of a lane, how far ahead of the vehicle the camera has already covered its whole swath:
  /// sqrt(R^2 - (lane_spacing_m / 2)^2) for the camera's effective range R. An interception
  /// that leaves the lane need not come back for that stretch (PathFollower::Params).
  double seen_ahead_m = 0.0;
  /// ... once the vehicle has flown this far along the lane facing down it:
  /// (lane_spacing_m / 2) / tan(hfov / 2), where the swath's edge comes into view.
  double seen_from_m = 0.0;
  double path_length_m = 0.0;
  double expected_time_s = 0.0;          ///< From rest at the first waypoint to rest at the last.
  double covered_fraction_search = 0.0;  ///< Of search_area, within half a swath of the path.
  double covered_fraction_arena = 0.0;   ///< Of the whole arena, likewise.
};

}  // namespace talon::control
