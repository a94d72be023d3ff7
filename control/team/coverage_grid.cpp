#include "control/team/coverage_grid.hpp"

#include <algorithm>
#include <cmath>

#include "control/common/require.hpp"

namespace talon::control {

CoverageGrid::CoverageGrid(const ConvexPolygon& area, double cell_m, double reach_m)
    : cell_m_(cell_m), reach_m_(reach_m) {
  TALON_CONTROL_REQUIRE(cell_m > 0.0 && std::isfinite(cell_m), "cell_m must be positive");
  TALON_CONTROL_REQUIRE(reach_m > 0.0 && std::isfinite(reach_m), "reach_m must be positive");
  const Eigen::Vector2d x_extent = area.ExtentAlong(Eigen::Vector2d::UnitX());
  const Eigen::Vector2d y_extent = area.ExtentAlong(Eigen::Vector2d::UnitY());
  min_W_ = {x_extent[0], y_extent[0]};
  nx_ = std::max(1, static_cast<int>(std::ceil((x_extent[1] - x_extent[0]) / cell_m)));
  ny_ = std::max(1, static_cast<int>(std::ceil((y_extent[1] - y_extent[0]) / cell_m)));
  covered_.assign(static_cast<std::size_t>(nx_) * ny_, false);
}

Eigen::Vector2d CoverageGrid::Centre(int ix, int iy) const {
  return min_W_ + cell_m_ * Eigen::Vector2d(ix + 0.5, iy + 0.5);
}

void CoverageGrid::MarkSeenFrom(const Eigen::Vector2d& p_W) {
  if (!p_W.allFinite()) return;
  const Eigen::Vector2d lo = (p_W - min_W_).array() / cell_m_ - reach_m_ / cell_m_;
  const Eigen::Vector2d hi = (p_W - min_W_).array() / cell_m_ + reach_m_ / cell_m_;
  const int ix0 = std::max(0, static_cast<int>(std::floor(lo.x())));
  const int iy0 = std::max(0, static_cast<int>(std::floor(lo.y())));
  const int ix1 = std::min(nx_ - 1, static_cast<int>(std::floor(hi.x())));
  const int iy1 = std::min(ny_ - 1, static_cast<int>(std::floor(hi.y())));
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      if ((Centre(ix, iy) - p_W).squaredNorm() <= reach_m_ * reach_m_) {
        covered_[static_cast<std::size_t>(iy) * nx_ + ix] = true;
      }
    }
  }
}

std::vector<Eigen::Vector2d> CoverageGrid::UncoveredCentres(const ConvexPolygon& region) const {
  std::vector<Eigen::Vector2d> centres;
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const Eigen::Vector2d centre = Centre(ix, iy);
      if (!covered_[static_cast<std::size_t>(iy) * nx_ + ix] && region.Contains(centre)) {
        centres.push_back(centre);
      }
    }
  }
  return centres;
}

std::optional<ConvexPolygon> CoverageGrid::UncoveredHull(const ConvexPolygon& region,
                                                         double min_area_m2) const {
  std::vector<Eigen::Vector2d> corners;
  const double half_m = 0.5 * cell_m_;
  for (const Eigen::Vector2d& centre : UncoveredCentres(region)) {
    for (const Eigen::Vector2d& offset :
         {Eigen::Vector2d(-half_m, -half_m), Eigen::Vector2d(half_m, -half_m),
          Eigen::Vector2d(half_m, half_m), Eigen::Vector2d(-half_m, half_m)}) {
      corners.push_back(centre + offset);
    }
  }
  std::optional<ConvexPolygon> hull = ConvexPolygon::Hull(std::move(corners));
  if (!hull) return std::nullopt;
  // Whole cells stick out of the region at its edges; the region bounds what is searched.
  for (const HalfPlane& edge : region.EdgeHalfPlanes()) {
    hull = hull->Clip(edge);
    if (!hull) return std::nullopt;
  }
  if (hull->Area_m2() < min_area_m2) return std::nullopt;
  return hull;
}

double CoverageGrid::CoveredFraction(const ConvexPolygon& region) const {
  int inside = 0;
  int covered = 0;
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      if (!region.Contains(Centre(ix, iy))) continue;
      ++inside;
      covered += covered_[static_cast<std::size_t>(iy) * nx_ + ix] ? 1 : 0;
    }
  }
  return inside == 0 ? 0.0 : static_cast<double>(covered) / inside;
}

}  // namespace talon::control
