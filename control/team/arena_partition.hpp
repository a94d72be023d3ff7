#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "control/geometry/convex_polygon.hpp"

namespace talon::control {

/// Splitting a search area among UAVs.
///
/// A power diagram (a Voronoi diagram with a weight per site) of sites p_i with weights w_i
/// gives site i the points x with |x - p_i|^2 - w_i <= |x - p_j|^2 - w_j for every j; each
/// such condition is a half-plane (for equal weights: the perpendicular bisector), so a cell
/// is the area clipped by the half-planes of the other sites, and stays convex. Equal weights
/// give the plain Voronoi partition.
struct PowerSite {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
  double weight_m2 = 0.0;
};

/// The cell of every site inside area, in site order. A cell may be empty (a site dominated
/// by others' weights, or two sites at one point: the later one gets nothing); empty cells are
/// std::nullopt. Throws std::invalid_argument when sites is empty or a site is not finite.
std::vector<std::optional<ConvexPolygon>> PowerCells(const ConvexPolygon& area,
                                                     const std::vector<PowerSite>& sites);

/// Voronoi cells of sites_W inside area (equal weights).
std::vector<std::optional<ConvexPolygon>> VoronoiCells(const ConvexPolygon& area,
                                                       const std::vector<Eigen::Vector2d>& sites_W);

/// Power cells of sites_W inside area with weights adjusted until every cell's area is within
/// tolerance (relative) of the mean, area / sites: equal search time for UAVs sweeping at one
/// speed and lane spacing. Each iteration is a Newton step w += dw with J dw = mean - area,
/// where J is the exact derivative of the cell areas (d area_i / d w_j = -L_ij / (2 |p_i -
/// p_j|) for a shared edge of length L_ij), damped by halving until the worst error shrinks,
/// so every cell stays non-empty. A plain w_i += gain * (mean - area_i) converges only
/// linearly, slowest along a chain of strips; this takes at most four iterations for 1% with
/// eight random or crowded sites in a box. When a Voronoi cell is empty (a site outside the
/// area, say), it starts instead from the weights that make the power cells the Voronoi cells
/// of the sites shrunk into the area, all non-empty. When tolerance is not met within
/// max_iterations (or no step improves), the best cells found are returned: check their areas
/// if it matters. Throws std::invalid_argument as PowerCells does, when two sites coincide,
/// tolerance <= 0 or max_iterations < 0.
std::vector<ConvexPolygon> EqualAreaCells(const ConvexPolygon& area,
                                          const std::vector<Eigen::Vector2d>& sites_W,
                                          double tolerance = 0.01, int max_iterations = 200);

/// Sites for splitting area among count UAVs into strips across its lanes: the centroids of
/// count strips of equal width stacked across lane_direction_W, ordered along the normal
/// (normal = lane direction turned +90 deg, so the strip furthest left of the lane direction
/// is last). The strips split ExtentAlong(normal) evenly; their Voronoi cells in a rectangle
/// are those strips, so every UAV flies whole lanes and none crosses another's. Throws
/// std::invalid_argument when count < 1 or lane_direction_W is zero or not finite.
std::vector<Eigen::Vector2d> StripSites(const ConvexPolygon& area,
                                        const Eigen::Vector2d& lane_direction_W, int count);

/// Which site each vehicle takes: the assignment minimising the total squared distance from
/// vehicles to their sites, solved exactly for up to 8 vehicles (by permutations) and greedily
/// (nearest pair first) beyond. result[i] is vehicle i's site index. Requires as many sites as
/// vehicles; throws std::invalid_argument otherwise.
std::vector<int> AssignSites(const std::vector<Eigen::Vector2d>& vehicles_W,
                             const std::vector<Eigen::Vector2d>& sites_W);

}  // namespace talon::control
