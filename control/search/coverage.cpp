#include "control/search/coverage.hpp"

#include <algorithm>
#include <cmath>

#include "control/common/require.hpp"

namespace talon::control {

double CoveredFraction(const ConvexPolygon& region, const Path& path, double reach_m,
                       double cell_m) {
  TALON_CONTROL_REQUIRE(std::isfinite(reach_m) && reach_m > 0.0,
                        "coverage reach must be positive, got " << reach_m);
  TALON_CONTROL_REQUIRE(std::isfinite(cell_m) && cell_m > 0.0,
                        "coverage cell must be positive, got " << cell_m);
  path.Validate();
  const Eigen::Vector2d x_extent = region.ExtentAlong(Eigen::Vector2d::UnitX());
  const Eigen::Vector2d y_extent = region.ExtentAlong(Eigen::Vector2d::UnitY());
  const int nx = std::max(1, static_cast<int>(std::ceil((x_extent[1] - x_extent[0]) / cell_m)));
  const int ny = std::max(1, static_cast<int>(std::ceil((y_extent[1] - y_extent[0]) / cell_m)));
  long inside = 0;
  long covered = 0;
  for (int ix = 0; ix < nx; ++ix) {
    for (int iy = 0; iy < ny; ++iy) {
      const Eigen::Vector2d p_W(x_extent[0] + (ix + 0.5) * cell_m,
                                y_extent[0] + (iy + 0.5) * cell_m);
      if (!region.Contains(p_W, 0.0)) continue;
      ++inside;
      if (path.HorizontalDistance_m(p_W) <= reach_m) ++covered;
    }
  }
  // A region thinner than a cell has no centre inside; report it by its area's centroid.
  if (inside == 0) return path.HorizontalDistance_m(region.Centroid_W()) <= reach_m ? 1.0 : 0.0;
  return static_cast<double>(covered) / static_cast<double>(inside);
}

}  // namespace talon::control
