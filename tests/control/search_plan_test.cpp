#include "control/search/search_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "control/frames/attitude.hpp"
#include "control/safety/geofence.hpp"
#include "control/search/coverage.hpp"
#include "control/search/path_follower.hpp"
#include "control/search/plan_svg.hpp"
#include "control/search/search_camera.hpp"

namespace talon::control {
namespace {

TEST(SearchCamera, LaneSpacingFromFieldOfViewAndRange) {
  // given 640 px across 90 degrees (f = 320 px), 10 m range, 10 % overlap
  SearchCamera camera;
  // then the swath is 2 * 10 * sin(45 deg) and the lanes 90 % of that
  EXPECT_NEAR(camera.FocalLength_px(), 320.0, 1e-9);
  EXPECT_NEAR(camera.SwathWidth_m(), 10.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(camera.LaneSpacing_m(), 0.9 * 10.0 * std::sqrt(2.0), 1e-12);
  // and a low resolution caps the range: 0.45 m * 160 px / 8 px = 9 m
  camera.width_px = 320;
  EXPECT_NEAR(camera.EffectiveRange_m(), 9.0, 1e-12);
}

TEST(SearchCamera, RejectsOutOfRangeFields) {
  SearchCamera camera;
  camera.hfov_rad = 0.0;
  EXPECT_THROW(camera.Validate(), std::invalid_argument);
  camera = SearchCamera{};
  camera.overlap_fraction = 1.0;
  EXPECT_THROW(camera.Validate(), std::invalid_argument);
  camera = SearchCamera{};
  camera.width_px = 0;
  EXPECT_THROW(camera.Validate(), std::invalid_argument);
}

TEST(CoveredFraction, HalfOfABoxWithinReachOfAnEdgeLane) {
  // A lane along y = 0 of a 10 x 10 box reaching 5 m covers exactly half of it.
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {10, 10});
  const Path lane{{{0, 0, 4}, {10, 0, 4}}};
  EXPECT_NEAR(CoveredFraction(box, lane, 5.0, 0.1), 0.5, 0.01);
  EXPECT_THROW(CoveredFraction(box, lane, 0.0), std::invalid_argument);
}

TEST(SearchPlan, MbzircDefaultsGiveThreeLanesAndFullCoverage) {
  // given the MBZIRC arena, a 5 m margin, 4 m altitude, 2 m/s, 640x480 at 90 degrees
  const SearchPlan plan = SearchPlan::Make(SearchPlan::Request{});
  // then the search area is 90 x 30 m, searched in 3 lanes 10 m apart, 290 m of path
  EXPECT_NEAR(plan.search_area.Area_m2(), 2700.0, 1e-9);
  EXPECT_EQ(plan.lane_count, 3);
  EXPECT_NEAR(plan.lane_spacing_m, 10.0, 1e-9);
  EXPECT_NEAR(plan.path_length_m, 290.0, 1e-9);
  // 290 m at 2 m/s is 145 s, and each of the 5 segments costs v / a = 2 s to stop and start
  EXPECT_NEAR(plan.expected_time_s, 155.0, 1e-9);
  EXPECT_NEAR(plan.covered_fraction_search, 1.0, 1e-12);
  EXPECT_GT(plan.covered_fraction_arena, 0.8);
  EXPECT_LT(plan.covered_fraction_arena, 1.0);
  // and a point 5 m off the lane is within the 10 m range from sqrt(10^2 - 5^2) behind it
  EXPECT_NEAR(plan.seen_ahead_m, std::sqrt(75.0), 1e-9);
  // from 5 m along the lane on: tan(45 deg) = 1, so the swath's edge 5 m off is 5 m ahead
  EXPECT_NEAR(plan.seen_from_m, 5.0, 1e-9);
}

TEST(SearchPlan, FlownThroughTheGeofenceItFinishesInsideTheNets) {
  // given a search 0.5 m from the nets, so the follower brakes right at the fence
  SearchPlan::Request request;
  request.margin_m = 0.5;
  request.clearance_m = 0.5;
  const SearchPlan plan = SearchPlan::Make(request);
  PathFollower follower(plan.path, request.follower);
  Geofence::Params fence_params;
  fence_params.area = request.arena;
  fence_params.decel_max_m_s2 = request.follower.accel_max_m_s2;
  const Geofence fence(fence_params);
  UavState state;
  state.p_WB = plan.path.p_W.front();
  double yaw_rad = 0.0;
  int acted = 0;
  // when a vehicle flies the filtered commands exactly (the mission loop's order)
  const double dt_s = 0.05;
  for (int tick = 0; tick < 10000 && !follower.Finished(); ++tick) {
    const auto wanted = follower.Step(state, dt_s).command;
    const auto safe = fence.Filter(state, wanted, dt_s);
    acted += safe.acted ? 1 : 0;
    state.v_WB = safe.command.v_WB;
    state.p_WB += state.v_WB * dt_s;
    yaw_rad += safe.command.yaw_rate_rad_s * dt_s;
    state.R_WB = Attitude{0, 0, yaw_rad}.R_WB();
    ASSERT_TRUE(fence.Contains(state.p_WB)) << "tick " << tick;
  }
  // then it covers the whole path without leaving the arena
  EXPECT_TRUE(follower.Finished());
  EXPECT_NEAR(follower.FlownFraction(), 1.0, 1e-12);
  RecordProperty("geofence_acted_ticks", acted);
}

TEST(SearchPlan, RejectsAltitudeOutsideTheFence) {
  SearchPlan::Request request;
  request.altitude_m = 30.0;
  try {
    SearchPlan::Make(request);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("outside the geofence band"), std::string::npos);
  }
  request = SearchPlan::Request{};
  request.margin_m = 25.0;
  EXPECT_THROW(SearchPlan::Make(request), std::invalid_argument);
}

TEST(PlanSvg, DrawsArenaSearchAreaAndPath) {
  const SearchPlan::Request request;
  const SearchPlan plan = SearchPlan::Make(request);
  const std::string svg = RenderPlanSvg(request.arena, plan);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);  // search area
  EXPECT_NE(svg.find("path 290.00 m"), std::string::npos) << svg;
  // The first lane starts at (5, 10): 20 px pad + 5 m * 8 px, and y flipped.
  EXPECT_NE(svg.find("60.00,"), std::string::npos);
}

}  // namespace
}  // namespace talon::control
