#include "control/team/arena_partition.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "control/common/require.hpp"

namespace talon::control {
namespace {

// Sites closer than this (relative to the arena's size) are one point: no bisector exists.
double CoincidentDistance_m(const ConvexPolygon& area) {
  const Eigen::Vector2d x = area.ExtentAlong(Eigen::Vector2d::UnitX());
  const Eigen::Vector2d y = area.ExtentAlong(Eigen::Vector2d::UnitY());
  return 1e-12 * std::max({std::abs(x[0]), std::abs(x[1]), std::abs(y[0]), std::abs(y[1]),
                           x[1] - x[0], y[1] - y[0]});
}

// The points where site i's power distance is at most site j's:
//   2 (p_j - p_i) . x <= |p_j|^2 - |p_i|^2 - (w_j - w_i),
// divided by 2 |p_j - p_i|. Written about the midpoint m (|p_j|^2 - |p_i|^2 = 2 d n . m) so
// that far-off coordinates do not cancel: offset = n . m + (w_i - w_j) / (2 d).
HalfPlane PowerHalfPlane(const PowerSite& i, const PowerSite& j) {
  const Eigen::Vector2d ij = j.p_W - i.p_W;
  const double d = ij.norm();
  const Eigen::Vector2d n = ij / d;
  return HalfPlane{n, n.dot(0.5 * (i.p_W + j.p_W)) + (i.weight_m2 - j.weight_m2) / (2.0 * d)};
}

std::vector<double> Areas_m2(const std::vector<std::optional<ConvexPolygon>>& cells) {
  std::vector<double> areas;
  areas.reserve(cells.size());
  for (const auto& cell : cells)
    areas.push_back(cell ? cell->Area_m2() : 0.0);
  return areas;
}

// Largest |area_i - mean| / mean; infinite when a cell is empty, so any full set beats it.
double RelativeAreaError(const std::vector<std::optional<ConvexPolygon>>& cells, double mean_m2) {
  double worst = 0.0;
  for (const auto& cell : cells) {
    if (!cell) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, std::abs(cell->Area_m2() - mean_m2) / mean_m2);
  }
  return worst;
}

// Weights whose power cells are all non-empty, for when the Voronoi cells are not (a site
// outside the area). The power diagram of p_i with w_i = |p_i|^2 - |p_i + t|^2 / s is the
// Voronoi diagram of q_i = (p_i + t) / s: expanding s |x - q_i|^2 leaves -2 p_i . x plus terms
// that are either common to all sites or absorbed by w_i. Choosing s and t to shrink the sites
// into a disc of half the depth of the area's centroid puts every q_i inside the area, in its
// own cell. Distinct sites (checked by the caller) have distinct q_i.
void ShrinkSitesIntoArea(const ConvexPolygon& area, std::vector<PowerSite>& sites) {
  Eigen::Vector2d mean_W = Eigen::Vector2d::Zero();
  for (const auto& site : sites)
    mean_W += site.p_W;
  mean_W /= static_cast<double>(sites.size());
  double radius_m = 0.0;
  for (const auto& site : sites)
    radius_m = std::max(radius_m, (site.p_W - mean_W).norm());
  const Eigen::Vector2d c_W = area.Centroid_W();
  const double s = 2.0 * radius_m / area.SignedDistance_m(c_W);
  const Eigen::Vector2d t_W = s * c_W - mean_W;  // So that q_i = c + (p_i - mean) / s.
  for (auto& site : sites) {
    site.weight_m2 = site.p_W.squaredNorm() - (site.p_W + t_W).squaredNorm() / s;
  }
}

// d area_i / d w_j of the power cells: moving the bisector of i and j by (dw_i) / (2 d_ij)
// sweeps their shared edge of length L_ij, so d area_i / d w_i = sum_j L_ij / (2 d_ij) and
// d area_i / d w_j = -L_ij / (2 d_ij): a graph Laplacian over neighbouring cells.
Eigen::MatrixXd AreaJacobian(const std::vector<ConvexPolygon>& cells,
                             const std::vector<PowerSite>& sites, double on_line_m) {
  const int n = static_cast<int>(sites.size());
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const auto& corners = cells[static_cast<size_t>(i)].corners_W();
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const PowerSite& si = sites[static_cast<size_t>(i)];
      const PowerSite& sj = sites[static_cast<size_t>(j)];
      const HalfPlane plane = PowerHalfPlane(si, sj);
      double shared_m = 0.0;
      for (size_t k = 0; k < corners.size(); ++k) {
        const Eigen::Vector2d& a = corners[k];
        const Eigen::Vector2d& b = corners[(k + 1) % corners.size()];
        if (std::abs(plane.DistanceInside(a)) <= on_line_m &&
            std::abs(plane.DistanceInside(b)) <= on_line_m) {
          shared_m += (b - a).norm();
        }
      }
      const double k_ij = shared_m / (2.0 * (sj.p_W - si.p_W).norm());
      jacobian(i, j) -= k_ij;
      jacobian(i, i) += k_ij;
    }
  }
  return jacobian;
}

std::vector<ConvexPolygon> Unwrap(const std::vector<std::optional<ConvexPolygon>>& cells) {
  std::vector<ConvexPolygon> out;
  out.reserve(cells.size());
  for (const auto& cell : cells)
    out.push_back(*cell);
  return out;
}

}  // namespace

std::vector<std::optional<ConvexPolygon>> PowerCells(const ConvexPolygon& area,
                                                     const std::vector<PowerSite>& sites) {
  TALON_CONTROL_REQUIRE(!sites.empty(), "power cells need at least one site");
  for (size_t i = 0; i < sites.size(); ++i) {
    TALON_CONTROL_REQUIRE(sites[i].p_W.allFinite() && std::isfinite(sites[i].weight_m2),
                          "site " << i << " is not finite (" << sites[i].p_W.x() << ", "
                                  << sites[i].p_W.y() << ", weight " << sites[i].weight_m2 << ")");
  }
  const double coincident_m = CoincidentDistance_m(area);
  std::vector<std::optional<ConvexPolygon>> cells;
  cells.reserve(sites.size());
  for (size_t i = 0; i < sites.size(); ++i) {
    std::optional<ConvexPolygon> cell = area;
    for (size_t j = 0; j < sites.size() && cell; ++j) {
      if (j == i) continue;
      if ((sites[j].p_W - sites[i].p_W).norm() <= coincident_m) {
        // One point, so the condition is w_i >= w_j everywhere or nowhere; on a tie the
        // earlier site keeps the cell, so that the result does not depend on rounding.
        const bool loses = sites[i].weight_m2 < sites[j].weight_m2 ||
                           (sites[i].weight_m2 == sites[j].weight_m2 && j < i);
        if (loses) cell.reset();
        continue;
      }
      cell = cell->Clip(PowerHalfPlane(sites[i], sites[j]));
    }
    cells.push_back(std::move(cell));
  }
  return cells;
}

std::vector<std::optional<ConvexPolygon>> VoronoiCells(
    const ConvexPolygon& area, const std::vector<Eigen::Vector2d>& sites_W) {
  std::vector<PowerSite> sites;
  sites.reserve(sites_W.size());
  for (const auto& p_W : sites_W)
    sites.push_back(PowerSite{p_W, 0.0});
  return PowerCells(area, sites);
}

std::vector<ConvexPolygon> EqualAreaCells(const ConvexPolygon& area,
                                          const std::vector<Eigen::Vector2d>& sites_W,
                                          double tolerance, int max_iterations) {
  TALON_CONTROL_REQUIRE(std::isfinite(tolerance) && tolerance > 0.0,
                        "area tolerance must be finite and > 0, got " << tolerance);
  TALON_CONTROL_REQUIRE(max_iterations >= 0, "max_iterations must be >= 0, got " << max_iterations);
  std::vector<PowerSite> sites;
  sites.reserve(sites_W.size());
  for (const auto& p_W : sites_W)
    sites.push_back(PowerSite{p_W, 0.0});
  // Validates emptiness and finiteness before the coincidence check needs finite numbers.
  std::vector<std::optional<ConvexPolygon>> cells = PowerCells(area, sites);
  const double coincident_m = CoincidentDistance_m(area);
  for (size_t i = 0; i < sites.size(); ++i) {
    for (size_t j = i + 1; j < sites.size(); ++j) {
      TALON_CONTROL_REQUIRE((sites[i].p_W - sites[j].p_W).norm() > coincident_m,
                            "sites " << i << " and " << j << " coincide at (" << sites[i].p_W.x()
                                     << ", " << sites[i].p_W.y() << ")");
    }
  }
  const double mean_m2 = area.Area_m2() / static_cast<double>(sites.size());
  if (RelativeAreaError(cells, mean_m2) == std::numeric_limits<double>::infinity()) {
    ShrinkSitesIntoArea(area, sites);
    cells = PowerCells(area, sites);
  }
  double error = RelativeAreaError(cells, mean_m2);
  TALON_CONTROL_REQUIRE(std::isfinite(error), "a site's starting cell is empty");
  const double on_line_m = 1e3 * CoincidentDistance_m(area);
  const int n = static_cast<int>(sites.size());
  // Newton's method on area(w) = mean with the Laplacian Jacobian, whose null space (adding
  // one constant to every weight changes nothing) is closed by the rank-one term; halving the
  // step until the worst error shrinks keeps every cell non-empty.
  for (int iteration = 0; iteration < max_iterations && error > tolerance; ++iteration) {
    const Eigen::MatrixXd jacobian = AreaJacobian(Unwrap(cells), sites, on_line_m);
    Eigen::VectorXd residual_m2(n);
    const std::vector<double> areas_m2 = Areas_m2(cells);
    for (int i = 0; i < n; ++i)
      residual_m2[i] = mean_m2 - areas_m2[static_cast<size_t>(i)];
    const Eigen::MatrixXd system =
        jacobian + Eigen::MatrixXd::Constant(n, n, 1.0 / static_cast<double>(n));
    const Eigen::VectorXd step_m2 = system.colPivHouseholderQr().solve(residual_m2);
    if (!step_m2.allFinite()) break;
    bool improved = false;
    for (double scale = 1.0; scale > 1e-6 && !improved; scale *= 0.5) {
      std::vector<PowerSite> trial = sites;
      for (int i = 0; i < n; ++i)
        trial[static_cast<size_t>(i)].weight_m2 += scale * step_m2[i];
      auto trial_cells = PowerCells(area, trial);
      const double trial_error = RelativeAreaError(trial_cells, mean_m2);
      if (trial_error < error) {
        sites = std::move(trial);
        cells = std::move(trial_cells);
        error = trial_error;
        improved = true;
      }
    }
    if (!improved) break;  // The best found so far is what the caller gets.
  }
  return Unwrap(cells);
}

std::vector<Eigen::Vector2d> StripSites(const ConvexPolygon& area,
                                        const Eigen::Vector2d& lane_direction_W, int count) {
  TALON_CONTROL_REQUIRE(count >= 1, "strip count must be >= 1, got " << count);
  TALON_CONTROL_REQUIRE(lane_direction_W.allFinite() && lane_direction_W.norm() > 0.0,
                        "lane direction must be finite and non-zero, got ("
                            << lane_direction_W.x() << ", " << lane_direction_W.y() << ")");
  const Eigen::Vector2d lane_W = lane_direction_W.normalized();
  const Eigen::Vector2d normal_W(-lane_W.y(), lane_W.x());  // Lane direction turned +90 deg.
  const Eigen::Vector2d extent_m = area.ExtentAlong(normal_W);
  const double width_m = (extent_m[1] - extent_m[0]) / count;
  std::vector<Eigen::Vector2d> sites_W;
  sites_W.reserve(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    std::optional<ConvexPolygon> strip = area;
    // The outer strips keep the area's own boundary: clipping exactly at the extent could
    // leave a sliver or nothing to rounding.
    if (k > 0) strip = strip->Clip(HalfPlane{-normal_W, -(extent_m[0] + k * width_m)});
    if (strip && k + 1 < count) {
      strip = strip->Clip(HalfPlane{normal_W, extent_m[0] + (k + 1) * width_m});
    }
    // A strip of a convex area between its extremes always has area.
    TALON_CONTROL_REQUIRE(strip.has_value(), "strip " << k << " of " << count << " is empty");
    sites_W.push_back(strip->Centroid_W());
  }
  return sites_W;
}

std::vector<int> AssignSites(const std::vector<Eigen::Vector2d>& vehicles_W,
                             const std::vector<Eigen::Vector2d>& sites_W) {
  TALON_CONTROL_REQUIRE(vehicles_W.size() == sites_W.size(),
                        "need as many sites as vehicles, got " << sites_W.size() << " sites for "
                                                               << vehicles_W.size() << " vehicles");
  for (size_t i = 0; i < vehicles_W.size(); ++i) {
    TALON_CONTROL_REQUIRE(vehicles_W[i].allFinite(), "vehicle " << i << " is not finite");
    TALON_CONTROL_REQUIRE(sites_W[i].allFinite(), "site " << i << " is not finite");
  }
  const int n = static_cast<int>(vehicles_W.size());
  const auto cost_m2 = [&](int vehicle, int site) {
    return (vehicles_W[static_cast<size_t>(vehicle)] - sites_W[static_cast<size_t>(site)])
        .squaredNorm();
  };
  std::vector<int> assignment(static_cast<size_t>(n));
  std::iota(assignment.begin(), assignment.end(), 0);
  if (n <= 8) {
    // 8! = 40320 permutations: exact and still well under a millisecond.
    std::vector<int> permutation = assignment;
    double best_m2 = std::numeric_limits<double>::infinity();
    do {
      double total_m2 = 0.0;
      for (int i = 0; i < n; ++i)
        total_m2 += cost_m2(i, permutation[static_cast<size_t>(i)]);
      if (total_m2 < best_m2) {
        best_m2 = total_m2;
        assignment = permutation;
      }
    } while (std::next_permutation(permutation.begin(), permutation.end()));
    return assignment;
  }
  // Greedy: the nearest remaining vehicle-site pair first; ties by index, so it is repeatable.
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(static_cast<size_t>(n * n));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      pairs.emplace_back(i, j);
  }
  std::stable_sort(pairs.begin(), pairs.end(), [&](const auto& a, const auto& b) {
    return cost_m2(a.first, a.second) < cost_m2(b.first, b.second);
  });
  std::vector<bool> vehicle_done(static_cast<size_t>(n), false);
  std::vector<bool> site_done(static_cast<size_t>(n), false);
  for (const auto& [vehicle, site] : pairs) {
    if (vehicle_done[static_cast<size_t>(vehicle)] || site_done[static_cast<size_t>(site)]) {
      continue;
    }
    assignment[static_cast<size_t>(vehicle)] = site;
    vehicle_done[static_cast<size_t>(vehicle)] = true;
    site_done[static_cast<size_t>(site)] = true;
  }
  return assignment;
}

}  // namespace talon::control
