#include "control/search/path_follower.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "control/frames/attitude.hpp"
#include "control/search/lawnmower_pattern.hpp"

namespace talon::control {
namespace {

// A vehicle that flies its command exactly (the command is already acceleration-limited),
// and turns at the commanded yaw rate.
struct PointMass {
  UavState state;
  double yaw_rad = 0.0;

  void Apply(const VelocityCommand& command, double dt_s) {
    state.v_WB = command.v_WB;
    state.p_WB += command.v_WB * dt_s;
    yaw_rad += command.yaw_rate_rad_s * dt_s;
    state.R_WB = Attitude{0, 0, yaw_rad}.R_WB();
  }
};

// Flies the follower's commands until `done` holds of the vehicle (at most 2000 s).
template <typename Done>
void FlyUntil(PathFollower& follower, PointMass& uav, Done done) {
  for (int i = 0; i < 100000 && !done(uav.state); ++i)
    uav.Apply(follower.Step(uav.state, 0.02).command, 0.02);
  ASSERT_TRUE(done(uav.state));
}

// The camera's swath covered 9 m ahead once 5 m of a segment is flown.
PathFollower::Params SeenAhead9From5() {
  PathFollower::Params params;
  params.seen_ahead_m = 9.0;
  params.seen_from_m = 5.0;
  return params;
}

Path MbzircPath() {
  LawnmowerPattern::Params params;
  params.lane_spacing_m = 12.73;
  return LawnmowerPattern(ConvexPolygon::Box({5, 5}, {95, 35}), params).path();
}

TEST(PathFollower, ExpectedDurationOfOneSegmentIsTrapezoidal) {
  PathFollower::Params params;
  params.speed_max_m_s = 2.0;
  params.accel_max_m_s2 = 1.0;
  // 10 m: 2 s up, 2 s down (4 m), 6 m at 2 m/s.
  EXPECT_NEAR(PathFollower::ExpectedDuration_s(Path{{{0, 0, 4}, {10, 0, 4}}}, params), 7.0, 1e-12);
  // 2 m never reaches 2 m/s: a triangle to sqrt(2) m/s.
  EXPECT_NEAR(PathFollower::ExpectedDuration_s(Path{{{0, 0, 4}, {2, 0, 4}}}, params),
              2.0 * std::sqrt(2.0), 1e-12);
  // Straight through a collinear waypoint there is no stop.
  EXPECT_NEAR(PathFollower::ExpectedDuration_s(Path{{{0, 0, 4}, {5, 0, 4}, {10, 0, 4}}}, params),
              7.0, 1e-12);
}

TEST(PathFollower, ReachesEveryWaypointWithinItsLimits) {
  // given the MBZIRC lawn-mower and a vehicle at rest at its start
  const Path path = MbzircPath();
  PathFollower::Params params;
  PathFollower follower(path, params);
  PointMass uav;
  uav.state.p_WB = path.p_W.front();
  const double dt_s = 0.02;
  std::vector<double> closest_m(path.p_W.size(), std::numeric_limits<double>::infinity());
  Eigen::Vector3d v_previous = Eigen::Vector3d::Zero();
  double t_s = 0.0;
  // when it flies until finished
  while (!follower.Finished() && t_s < 1000.0) {
    const auto out = follower.Step(uav.state, dt_s);
    // then every command is within the speed and acceleration limits
    ASSERT_LE(out.command.v_WB.norm(), params.speed_max_m_s + 1e-9) << "t = " << t_s;
    ASSERT_LE((out.command.v_WB - v_previous).norm(), params.accel_max_m_s2 * dt_s + 1e-9)
        << "t = " << t_s;
    ASSERT_LE(std::abs(out.command.yaw_rate_rad_s), params.yaw.yaw_rate_max_rad_s + 1e-12);
    v_previous = out.command.v_WB;
    uav.Apply(out.command, dt_s);
    t_s += dt_s;
    for (size_t i = 0; i < path.p_W.size(); ++i) {
      closest_m[i] = std::min(closest_m[i], (uav.state.p_WB - path.p_W[i]).norm());
    }
  }
  // and it passed within tolerance of every waypoint, covered the whole path
  ASSERT_TRUE(follower.Finished());
  for (size_t i = 0; i < path.p_W.size(); ++i) {
    EXPECT_LE(closest_m[i], params.waypoint_tolerance_m) << "waypoint " << i;
  }
  EXPECT_NEAR(follower.FlownFraction(), 1.0, 1e-12);
  // and took about the expected time: each stop ends up to sqrt(2 * tol / a) early
  const double expected_s = PathFollower::ExpectedDuration_s(path, params);
  const double slack_s =
      path.SegmentCount() * std::sqrt(2.0 * params.waypoint_tolerance_m / params.accel_max_m_s2);
  EXPECT_NEAR(t_s, expected_s, slack_s);
}

TEST(PathFollower, FacesAlongTheLane) {
  const Path path{{{0, 0, 4}, {0, 40, 4}}};
  PathFollower follower(path, PathFollower::Params{});
  PointMass uav;
  uav.state.p_WB = path.p_W.front();
  for (int i = 0; i < 500; ++i)
    uav.Apply(follower.Step(uav.state, 0.02).command, 0.02);
  EXPECT_NEAR(uav.yaw_rad, std::numbers::pi / 2, 1e-3);
}

TEST(PathFollower, ResumesWhereItLeftOffAfterAnInterruption) {
  // given the follower halfway along the first lane (5,10) -> (95,10)
  const Path path = MbzircPath();
  PathFollower follower(path, PathFollower::Params{});
  PointMass uav;
  uav.state.p_WB = path.p_W.front();
  while (uav.state.p_WB.x() < 50.0)
    uav.Apply(follower.Step(uav.state, 0.02).command, 0.02);
  const double flown = follower.FlownFraction();
  EXPECT_NEAR(flown, 45.0 / 290.0, 0.01);
  // when an interception takes the vehicle off to (52, 18), above the second lane
  uav.state.p_WB = {52, 18, 4};
  uav.state.v_WB = {0, 1, 0};
  follower.ResumeFrom(uav.state);
  // then it rejoins the first lane where it left it, not the nearer second lane
  auto out = follower.Step(uav.state, 0.02);
  EXPECT_TRUE(out.rejoining);
  EXPECT_EQ(out.segment, 0);
  EXPECT_NEAR(out.p_W_target.x(), 5.0 + flown * 290.0, 1e-9);
  EXPECT_NEAR(out.p_W_target.y(), 10.0, 1e-9);
  // and the fraction covered does not grow while it is away from the path
  EXPECT_NEAR(out.flown_fraction, flown, 1e-12);
  // and it goes on to finish the whole path
  for (int i = 0; i < 20000 && !follower.Finished(); ++i) {
    uav.Apply(follower.Step(uav.state, 0.02).command, 0.02);
  }
  EXPECT_TRUE(follower.Finished());
  EXPECT_NEAR(follower.FlownFraction(), 1.0, 1e-12);
}

TEST(PathFollower, DoesNotFlyBackOverTheStretchTheCameraSawAhead) {
  // given a 50 m lane flown to x 10, with the camera's swath covered 9 m ahead from 5 m on
  const Path path{{{0, 0, 4}, {50, 0, 4}}};
  PathFollower follower(path, SeenAhead9From5());
  PointMass uav;
  uav.state.p_WB = path.p_W.front();
  const auto past_x10 = [](const UavState& state) { return state.p_WB.x() >= 10.0; };
  FlyUntil(follower, uav, past_x10);
  const double reached_m = uav.state.p_WB.x();
  // when an interception carries the vehicle along the lane to (16, 1.5)
  uav.state.p_WB = {16, 1.5, 4};
  follower.ResumeFrom(uav.state);
  // then it rejoins 9 m past where it left, not back where it left
  const PathFollower::Output out = follower.Step(uav.state, 0.02);
  EXPECT_TRUE(out.rejoining);
  EXPECT_NEAR(out.p_W_target.x(), reached_m + 9.0, 0.05);
  EXPECT_NEAR(follower.FlownFraction(), (reached_m + 9.0) / 50.0, 0.05 / 50.0);
  // and a second interruption before it is back on the lane credits nothing more
  uav.state.p_WB = {30, 3, 4};
  follower.ResumeFrom(uav.state);
  EXPECT_NEAR(follower.Step(uav.state, 0.02).p_W_target.x(), reached_m + 9.0, 0.05);
  // and without the credit it goes back to where it left
  PathFollower plain(path, PathFollower::Params{});
  uav.state.p_WB = path.p_W.front();
  uav.state.v_WB.setZero();
  FlyUntil(plain, uav, past_x10);
  uav.state.p_WB = {16, 1.5, 4};
  plain.ResumeFrom(uav.state);
  EXPECT_NEAR(plain.Step(uav.state, 0.02).p_W_target.x(), 10.0, 0.05);
}

TEST(PathFollower, CreditsNothingSeenAheadUntilSeenFromIsFlownPastATurn) {
  // given a corner (0,0) -> (20,0) -> (20,20) and the swath's edge in view from 5 m along
  const Path path{{{0, 0, 4}, {20, 0, 4}, {20, 20, 4}}};
  PathFollower follower(path, SeenAhead9From5());
  PointMass uav;
  uav.state.p_WB = path.p_W.front();
  // when it is interrupted 3 m up the second segment, just past the turn
  FlyUntil(follower, uav, [](const UavState& state) { return state.p_WB.y() >= 3.0; });
  const double reached_m = uav.state.p_WB.y();
  uav.state.p_WB = {22, 8, 4};
  uav.state.v_WB.setZero();
  follower.ResumeFrom(uav.state);
  // then it comes back to where it left: the camera was still turning
  const PathFollower::Output out = follower.Step(uav.state, 0.02);
  EXPECT_EQ(out.segment, 1);
  EXPECT_NEAR(out.p_W_target.y(), reached_m, 0.05);
  // and once it has rejoined and flown 5 m more of it, an interruption is credited
  FlyUntil(follower, uav, [&](const UavState& state) { return state.p_WB.y() >= reached_m + 5.5; });
  const double reached_again_m = uav.state.p_WB.y();
  uav.state.p_WB = {22, 8, 4};
  follower.ResumeFrom(uav.state);
  EXPECT_NEAR(follower.Step(uav.state, 0.02).p_W_target.y(), std::min(reached_again_m + 9.0, 20.0),
              0.05);
}

TEST(PathFollower, RejectsANegativeSeenAhead) {
  PathFollower::Params params;
  params.seen_ahead_m = -1.0;
  EXPECT_THROW(PathFollower(Path{{{0, 0, 4}, {1, 0, 4}}}, params), std::invalid_argument);
}

TEST(PathFollower, GoesBackForPartsLeftUnfinished) {
  // given an interruption that lands the vehicle at the start of the last lane
  const Path path = MbzircPath();
  PathFollower follower(path, PathFollower::Params{});
  PointMass uav;
  uav.state.p_WB = path.p_W.front();
  for (int i = 0; i < 200; ++i)
    uav.Apply(follower.Step(uav.state, 0.02).command, 0.02);
  uav.state.p_WB = path.p_W[4];
  uav.state.v_WB.setZero();
  // when it resumes from there, the nearest unfinished part is the last lane
  follower.ResumeFrom(uav.state);
  EXPECT_EQ(follower.Step(uav.state, 0.02).segment, 4);
  // then after the last lane it returns for the rest and still finishes everything
  for (int i = 0; i < 50000 && !follower.Finished(); ++i) {
    uav.Apply(follower.Step(uav.state, 0.02).command, 0.02);
  }
  EXPECT_TRUE(follower.Finished());
  EXPECT_NEAR(follower.FlownFraction(), 1.0, 1e-12);
}

TEST(PathFollower, RejectsBadInput) {
  EXPECT_THROW(PathFollower(Path{{{0, 0, 4}}}, PathFollower::Params{}), std::invalid_argument);
  EXPECT_THROW(PathFollower(Path{{{0, 0, 4}, {0, 0, 4}}}, PathFollower::Params{}),
               std::invalid_argument);
  PathFollower::Params bad;
  bad.accel_max_m_s2 = 0.0;
  EXPECT_THROW(PathFollower(Path{{{0, 0, 4}, {1, 0, 4}}}, bad), std::invalid_argument);
  PathFollower follower(Path{{{0, 0, 4}, {1, 0, 4}}}, PathFollower::Params{});
  EXPECT_THROW(follower.Step(UavState{}, 0.0), std::invalid_argument);
  UavState nan_state;
  nan_state.p_WB.x() = std::nan("");
  EXPECT_THROW(follower.Step(nan_state, 0.02), std::invalid_argument);
}

}  // namespace
}  // namespace talon::control
