#include "control/guidance/revisit_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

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
  const RevisitPlanner planner(RevisitPlanner::Params{});
  EXPECT_THROW(planner.ComputeViewpoint({std::nan(""), 0, 0}, {0, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace talon::control
