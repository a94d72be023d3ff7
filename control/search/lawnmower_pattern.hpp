#pragma once

#include <Eigen/Core>
#include <optional>

#include "control/geometry/convex_polygon.hpp"
#include "control/search/path.hpp"

namespace talon::control {

/// A boustrophedon search path over a convex polygon at one altitude. Lanes run along
/// lane_direction; their count is the polygon's width across them divided by the lane
/// spacing, rounded up, and they are spread evenly, so the spacing actually flown is at
/// most the one asked for and every point of the polygon lies within half of it of a lane.
/// Each lane spans the polygon's extent over its whole strip (not just its centre line), so
/// that guarantee holds for slanted edges too; there a lane end may stand outside the
/// polygon by up to (spacing / 2) / tan(angle between edge and lane). Params::fly_area pulls
/// lane ends back inside a polygon (the arena less a clearance from the nets); where it has
/// to, the guarantee gives way, and CoveredFraction says by how much.
class LawnmowerPattern {
 public:
  struct Params {
    double lane_spacing_m = 0.0;  ///< Usually SearchCamera::LaneSpacing_m().
    double altitude_m = 4.0;
    /// Heading of the lanes, counter-clockwise from east; by default along the longest edge,
    /// which gives the fewest turns.
    std::optional<double> lane_direction_rad;
    /// Where the vehicle is; the path starts at the lane end nearest to it.
    std::optional<Eigen::Vector2d> p_W_start;
    /// Lanes are clipped to this polygon; a lane left with nothing is dropped.
    std::optional<ConvexPolygon> fly_area;
  };

  /// Throws std::invalid_argument when lane_spacing_m is not positive or altitude_m or the
  /// direction is not finite.
  LawnmowerPattern(const ConvexPolygon& area, const Params& params);

  const Path& path() const { return path_; }
  int lane_count() const { return lane_count_; }
  /// The spacing flown, width / lane_count: at most Params::lane_spacing_m.
  double lane_spacing_m() const { return lane_spacing_m_; }
  const Eigen::Vector2d& lane_direction_W() const { return lane_direction_W_; }

 private:
  Path path_;
  int lane_count_ = 0;
  double lane_spacing_m_ = 0.0;
  Eigen::Vector2d lane_direction_W_ = Eigen::Vector2d::UnitX();
};

}  // namespace talon::control
