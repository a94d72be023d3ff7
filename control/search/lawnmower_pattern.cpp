#include "control/search/lawnmower_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/common/require.hpp"

namespace talon::control {
namespace {

struct Lane {
  Eigen::Vector2d start_W = Eigen::Vector2d::Zero();
  Eigen::Vector2d end_W = Eigen::Vector2d::Zero();
};

// The four ways to fly the same lanes (all given low end first): first lane or last, and
// which end first. Returns the one, alternated, whose first waypoint is nearest p_W_start.
std::vector<Lane> ChooseStart(std::vector<Lane> lanes, const Eigen::Vector2d& p_W_start) {
  std::vector<Lane> best;
  double best_m = std::numeric_limits<double>::infinity();
  for (int reverse_order = 0; reverse_order < 2; ++reverse_order) {
    for (int flip_first = 0; flip_first < 2; ++flip_first) {
      std::vector<Lane> candidate = lanes;
      if (reverse_order) std::reverse(candidate.begin(), candidate.end());
      for (size_t k = 0; k < candidate.size(); ++k) {
        if ((k % 2 == 1) != static_cast<bool>(flip_first)) {
          std::swap(candidate[k].start_W, candidate[k].end_W);
        }
      }
      const double distance_m = (candidate.front().start_W - p_W_start).norm();
      if (distance_m < best_m - 1e-9) {
        best_m = distance_m;
        best = std::move(candidate);
      }
    }
  }
  return best;
}

}  // namespace

LawnmowerPattern::LawnmowerPattern(const ConvexPolygon& area, const Params& params) {
  TALON_CONTROL_REQUIRE(std::isfinite(params.lane_spacing_m) && params.lane_spacing_m > 0.0,
                        "lane spacing must be positive, got " << params.lane_spacing_m << " m");
  TALON_CONTROL_REQUIRE(std::isfinite(params.altitude_m),
                        "search altitude must be finite, got " << params.altitude_m);
  TALON_CONTROL_REQUIRE(!params.lane_direction_rad || std::isfinite(*params.lane_direction_rad),
                        "lane direction must be finite");
  TALON_CONTROL_REQUIRE(!params.p_W_start || params.p_W_start->allFinite(),
                        "start position must be finite");

  lane_direction_W_ = params.lane_direction_rad
                          ? Eigen::Vector2d(std::cos(*params.lane_direction_rad),
                                            std::sin(*params.lane_direction_rad))
                          : area.LongestEdgeDirection_W();
  const Eigen::Vector2d across_W(-lane_direction_W_.y(), lane_direction_W_.x());
  const Eigen::Vector2d across_extent = area.ExtentAlong(across_W);
  const double width_m = across_extent[1] - across_extent[0];
  // The small tolerance keeps a width of exactly k spacings at k lanes despite rounding.
  lane_count_ = std::max(1, static_cast<int>(std::ceil(width_m / params.lane_spacing_m - 1e-9)));
  lane_spacing_m_ = width_m / lane_count_;

  std::vector<Lane> lanes;
  for (int k = 0; k < lane_count_; ++k) {
    const double strip_lo_m = across_extent[0] + k * lane_spacing_m_;
    const double strip_hi_m = strip_lo_m + lane_spacing_m_;
    const double centre_m = 0.5 * (strip_lo_m + strip_hi_m);
    std::optional<ConvexPolygon> strip = area.Clip(HalfPlane{across_W, strip_hi_m});
    if (strip) strip = strip->Clip(HalfPlane{-across_W, -strip_lo_m});
    TALON_CONTROL_REQUIRE(strip.has_value(), "lane " << k << " strip is empty");
    const Eigen::Vector2d along = strip->ExtentAlong(lane_direction_W_);
    Lane lane{centre_m * across_W + along[0] * lane_direction_W_,
              centre_m * across_W + along[1] * lane_direction_W_};
    if (params.fly_area) {
      const auto clipped = params.fly_area->ClipSegment(lane.start_W, lane.end_W);
      if (!clipped) continue;
      lane = Lane{clipped->first, clipped->second};
    }
    lanes.push_back(lane);
  }
  TALON_CONTROL_REQUIRE(!lanes.empty(), "no lane of the search area lies inside the fly area");
  // Boustrophedon: every other lane flown backwards.
  if (params.p_W_start) {
    lanes = ChooseStart(std::move(lanes), *params.p_W_start);
  } else {
    for (size_t k = 1; k < lanes.size(); k += 2)
      std::swap(lanes[k].start_W, lanes[k].end_W);
  }

  for (const Lane& lane : lanes) {
    path_.p_W.emplace_back(lane.start_W.x(), lane.start_W.y(), params.altitude_m);
    path_.p_W.emplace_back(lane.end_W.x(), lane.end_W.y(), params.altitude_m);
  }
}

}  // namespace talon::control
