#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "control/geometry/convex_polygon.hpp"

namespace talon::control {

/// Which parts of an area a team has searched, on a grid of square cells: a cell is covered
/// once a searching UAV has passed within reach_m of its centre (half a lane spacing: what
/// the camera sweeps to each side of the track). The task manager keeps one to know what a
/// failed UAV left unsearched.
class CoverageGrid {
 public:
  /// Throws std::invalid_argument when cell_m or reach_m is not positive.
  CoverageGrid(const ConvexPolygon& area, double cell_m, double reach_m);

  void MarkSeenFrom(const Eigen::Vector2d& p_W);
  /// Centres of the cells inside region that are not covered.
  std::vector<Eigen::Vector2d> UncoveredCentres(const ConvexPolygon& region) const;
  /// The smallest convex region holding the uncovered cells of region (each cell whole), or
  /// nullopt when they span less than min_area_m2. Convex, so a UAV can sweep it.
  std::optional<ConvexPolygon> UncoveredHull(const ConvexPolygon& region, double min_area_m2) const;
  double CoveredFraction(const ConvexPolygon& region) const;

 private:
  Eigen::Vector2d Centre(int ix, int iy) const;

  Eigen::Vector2d min_W_;
  double cell_m_;
  double reach_m_;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<bool> covered_;
};

}  // namespace talon::control
