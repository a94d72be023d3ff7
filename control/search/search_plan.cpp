#include "control/search/search_plan.hpp"

#include <algorithm>
#include <cmath>

#include "control/common/require.hpp"
#include "control/safety/geofence.hpp"
#include "control/search/coverage.hpp"
#include "control/search/lawnmower_pattern.hpp"

namespace talon::control {

SearchPlan SearchPlan::Make(const Request& request) {
  request.camera.Validate();
  Geofence::Params fence_params;
  fence_params.area = request.arena;
  fence_params.z_min_m = request.z_min_m;
  fence_params.z_max_m = request.z_max_m;
  const Geofence fence(fence_params);
  fence.RequireAltitudeInside(request.altitude_m);

  SearchPlan plan;
  plan.search_area = request.arena.Inset(request.margin_m);
  plan.swath_width_m = request.camera.SwathWidth_m();
  LawnmowerPattern::Params lawnmower;
  lawnmower.lane_spacing_m = request.camera.LaneSpacing_m();
  lawnmower.altitude_m = request.altitude_m;
  lawnmower.lane_direction_rad = request.lane_direction_rad;
  lawnmower.p_W_start = request.p_W_start;
  TALON_CONTROL_REQUIRE(std::isfinite(request.clearance_m) && request.clearance_m >= 0.0,
                        "clearance_m must be >= 0, got " << request.clearance_m);
  lawnmower.fly_area = request.arena.Inset(std::min(request.clearance_m, request.margin_m));
  const LawnmowerPattern pattern(plan.search_area, lawnmower);
  plan.path = pattern.path();
  plan.lane_spacing_m = pattern.lane_spacing_m();
  plan.lane_count = pattern.lane_count();
  const double range_m = request.camera.EffectiveRange_m();
  const double half_spacing_m = 0.5 * plan.lane_spacing_m;
  // The swath, 2 R sin(hfov / 2), is narrower than 2 R, so a lane's edge is always in range.
  plan.seen_ahead_m = std::sqrt(std::max(0.0, range_m * range_m - half_spacing_m * half_spacing_m));
  plan.seen_from_m = half_spacing_m / std::tan(0.5 * request.camera.hfov_rad);
  plan.path_length_m = plan.path.Length_m();
  // A single lane over a sliver is one segment; a lane of zero length cannot be followed.
  plan.path.Validate();
  plan.expected_time_s = PathFollower::ExpectedDuration_s(plan.path, request.follower);
  const double reach_m = 0.5 * plan.swath_width_m;
  plan.covered_fraction_search =
      CoveredFraction(plan.search_area, plan.path, reach_m, request.coverage_cell_m);
  plan.covered_fraction_arena =
      CoveredFraction(request.arena, plan.path, reach_m, request.coverage_cell_m);
  return plan;
}

}  // namespace talon::control
