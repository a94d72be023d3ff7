#include "control/guidance/revisit_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "control/frames/angles.hpp"
#include "control/frames/attitude.hpp"

namespace talon::control {
namespace {

TEST(RevisitPlanner, ViewpointIsAStandOffTowardTheVehicleFacingTheBalloon) {
  // given a balloon at (50, 20, 3) and the vehicle to its west at (40, 20, 4)
  RevisitPlanner::Params params;
  params.standoff_m = 4.0;
  const RevisitPlanner planner(params);
  // when
  const auto viewpoint = planner.ComputeViewpoint({50, 20, 3}, {40, 20, 4});
  // then it stands 4 m west of the balloon at its height, facing east
  ASSERT_TRUE(viewpoint.has_value());
  EXPECT_NEAR((viewpoint->p_WG - Eigen::Vector3d(46, 20, 3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(viewpoint->yaw_WG_rad, 0.0, 1e-12);
}

TEST(RevisitPlanner, ViewpointSwingsRoundToStayInsideTheFence) {
  // given a balloon 2 m from the west net and the vehicle beyond it to the west
  Geofence::Params fence_params;
  fence_params.area = ConvexPolygon::Box({0, 0}, {100, 40});
  const Geofence fence(fence_params);
  RevisitPlanner::Params params;
  params.standoff_m = 4.0;
  params.fence_margin_m = 1.0;
  const RevisitPlanner planner(params);
  const auto viewpoint = planner.ComputeViewpoint({2, 20, 3}, {1, 20, 4}, &fence);
  // then the viewpoint is 4 m from the balloon, at least 1 m inside, and faces the balloon
  ASSERT_TRUE(viewpoint.has_value());
  EXPECT_NEAR((viewpoint->p_WG - Eigen::Vector3d(2, 20, 3)).norm(), 4.0, 1e-9);
  EXPECT_GE(fence_params.area.SignedDistance_m(viewpoint->p_WG.head<2>()), 1.0);
  const Eigen::Vector3d to_balloon = Eigen::Vector3d(2, 20, 3) - viewpoint->p_WG;
  EXPECT_NEAR(WrapAngle(viewpoint->yaw_WG_rad - std::atan2(to_balloon.y(), to_balloon.x())), 0.0,
              1e-9);
  // and in a fence too small for the stand-off there is none
  fence_params.area = ConvexPolygon::Box({0, 0}, {3, 3});
  const Geofence tiny(fence_params);
  EXPECT_FALSE(planner.ComputeViewpoint({1.5, 1.5, 3}, {0, 0, 4}, &tiny).has_value());
}

TEST(RevisitPlanner, ViewpointSwingsRoundClearOfKnownPoles) {
  // given a balloon at (50, 20, 3), the vehicle west of it, and a pole 4 m west of the balloon
  // (where the viewpoint would stand) and another 10 degrees round to the south
  RevisitPlanner::Params params;
  params.standoff_m = 4.0;
  params.pole_clearance_m = 2.0;
  const RevisitPlanner planner(params);
  const Eigen::Vector2d p_W_balloon(50, 20);
  const auto at_bearing = [&](double bearing_deg) {
    const double rad = bearing_deg * std::numbers::pi / 180.0;
    return Eigen::Vector2d(p_W_balloon + 4.0 * Eigen::Vector2d(std::cos(rad), std::sin(rad)));
  };
  const std::vector<PoleObstacle> poles = {{at_bearing(180.0), 3.5}, {at_bearing(200.0), 3.5}};
  // when
  const auto viewpoint = planner.ComputeViewpoint({50, 20, 3}, {40, 20, 4}, nullptr, poles);
  // then it stands at the stand-off, 2 m or more from each pole: 30 degrees round to the north
  // (a chord of 2 * 4 * sin(15 deg) = 2.07 m from the first pole), the nearer southern points
  // being within 2 m of one or the other
  ASSERT_TRUE(viewpoint.has_value());
  EXPECT_NEAR((viewpoint->p_WG.head<2>() - p_W_balloon).norm(), 4.0, 1e-9);
  for (const PoleObstacle& pole : poles) {
    EXPECT_GE((viewpoint->p_WG.head<2>() - pole.p_W).norm(), 2.0);
  }
  EXPECT_NEAR((viewpoint->p_WG.head<2>() - at_bearing(150.0)).norm(), 0.0, 1e-9);
}

TEST(RevisitPlanner, WithPolesAllRoundTheViewpointIsTheFirstInsideTheFence) {
  RevisitPlanner::Params params;
  params.standoff_m = 4.0;
  params.pole_clearance_m = 5.0;
  const RevisitPlanner planner(params);
  // a pole on the balloon itself: every point at the stand-off is within 5 m of it
  const auto viewpoint =
      planner.ComputeViewpoint({50, 20, 3}, {40, 20, 4}, nullptr, {{Eigen::Vector2d(50, 20), 3.5}});
  ASSERT_TRUE(viewpoint.has_value());
  EXPECT_NEAR((viewpoint->p_WG - Eigen::Vector3d(46, 20, 3)).norm(), 0.0, 1e-12);
}

TEST(RevisitPlanner, CommandsStopAtTheViewpointAndLook) {
  RevisitPlanner::Params params;
  params.speed_max_m_s = 2.0;
  params.accel_max_m_s2 = 1.0;
  const RevisitPlanner planner(params);
  const RevisitPlanner::Viewpoint viewpoint{{10, 0, 4}, std::numbers::pi / 2};
  UavState state;
  state.p_WB = {9.5, 0, 4};
  // 0.5 m out: sqrt(2 * 1 * 0.5) = 1 m/s toward it, turning left at the limit
  auto out = planner.Command(state, viewpoint);
  EXPECT_NEAR((out.command.v_WB - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_GT(out.command.yaw_rate_rad_s, 0.0);
  EXPECT_FALSE(out.arrived);
  // there and facing north: arrived
  state.p_WB = {10, 0.1, 4};
  state.R_WB = Attitude{0, 0, std::numbers::pi / 2}.R_WB();
  out = planner.Command(state, viewpoint);
  EXPECT_TRUE(out.arrived);
}

TEST(RevisitPlanner, RejectsBadParamsAndNaN) {
  RevisitPlanner::Params bad;
  bad.standoff_m = 0.0;
  EXPECT_THROW(RevisitPlanner{bad}, std::invalid_argument);
  RevisitPlanner::Params negative_clearance;
  negative_clearance.pole_clearance_m = -1.0;
  EXPECT_THROW(RevisitPlanner{negative_clearance}, std::invalid_argument);
  const RevisitPlanner planner(RevisitPlanner::Params{});
  EXPECT_THROW(planner.ComputeViewpoint({std::nan(""), 0, 0}, {0, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace talon::control
