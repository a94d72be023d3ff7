#pragma once

#include <string>
#include <vector>

#include "control/geometry/convex_polygon.hpp"
#include "control/search/search_plan.hpp"

namespace talon::control {

/// A standalone SVG of a search plan, north up, 1 m = pixels_per_m: the arena outline, the
/// search area (dashed), the camera's swept band (the path stroked a swath wide, round
/// joins, which is exactly the set within half a swath of it), the path, its start (green)
/// and end (red), and a caption with the plan's figures.
std::string RenderPlanSvg(const ConvexPolygon& arena, const SearchPlan& plan,
                          double pixels_per_m = 8.0);

/// The same for a team: plans[k] is UAV k's search of its own cell. Each cell is shaded in
/// the UAV's colour under its band and path, with a caption line per UAV. Throws when plans
/// is empty or a plan has no path.
std::string RenderTeamPlanSvg(const ConvexPolygon& arena, const std::vector<SearchPlan>& plans,
                              double pixels_per_m = 8.0);

}  // namespace talon::control
