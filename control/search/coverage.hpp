#pragma once

#include "control/geometry/convex_polygon.hpp"
#include "control/search/path.hpp"

namespace talon::control {

/// Share of region's area within reach_m (horizontally) of the path: the area a camera that
/// sees reach_m either side of its track has swept. Estimated on a grid of cell_m squares,
/// counting cell centres inside region, so it is exact to about cell_m / sqrt(area).
/// Throws std::invalid_argument on a non-positive reach or cell, or an invalid path.
double CoveredFraction(const ConvexPolygon& region, const Path& path, double reach_m,
                       double cell_m = 0.25);

}  // namespace talon::control
