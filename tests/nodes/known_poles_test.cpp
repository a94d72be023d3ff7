// The poles the clearance filter keeps the vehicle from, built from the world model's beliefs.
#include "nodes/mission/known_poles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace talon::nodes {
namespace {

perception::BalloonEstimate ConfirmedAt(const Eigen::Vector3d& p_WT, std::int64_t track_id) {
  perception::BalloonEstimate estimate;
  estimate.track_id = track_id;
  estimate.confirmed = true;
  estimate.p_WT = p_WT;
  estimate.range_m = 6.0;
  estimate.range_sigma_m = 0.2;
  estimate.box_px = cv::Rect2d(300.0, 200.0, 20.0, 20.0);
  return estimate;
}

bool HasPoleAt(const std::vector<control::PoleObstacle>& poles, const Eigen::Vector2d& p_W) {
  return std::any_of(poles.begin(), poles.end(), [&](const control::PoleObstacle& pole) {
    return (pole.p_W - p_W).norm() < 1e-9;
  });
}

class KnownPolesTest : public ::testing::Test {
 protected:
  // The target (belief 1) at (20, 10), a second sighting 2.4 m off it (belief 2, the target
  // seen with a range error), and another balloon 8 m off (belief 3).
  KnownPolesTest() {
    world_.Update({ConfirmedAt({20.0, 10.0, 2.5}, 1), ConfirmedAt({22.0, 11.3, 2.3}, 2),
                   ConfirmedAt({28.0, 10.0, 3.0}, 3)},
                  1.0);
    input_.world = &world_;
    input_.params = &params_;
    input_.target = 1;
  }

  WorldModel world_;
  MissionParams params_;
  KnownPolesInput input_;
};

TEST_F(KnownPolesTest, OutsideAnApproachEveryBeliefIsAPoleTopBalloonHigh) {
  const std::vector<control::PoleObstacle> poles = KnownPoles(input_);
  ASSERT_EQ(poles.size(), 3u);
  EXPECT_TRUE(HasPoleAt(poles, {20.0, 10.0}));
  EXPECT_TRUE(HasPoleAt(poles, {22.0, 11.3}));
  EXPECT_TRUE(HasPoleAt(poles, {28.0, 10.0}));
  EXPECT_DOUBLE_EQ(poles.front().top_z_m, 2.5 + 0.225);
}

TEST_F(KnownPolesTest, ApproachingTheTargetAndWhatLiesWithinSameBalloonAsTargetAreNotPoles) {
  input_.approaching = true;
  const std::vector<control::PoleObstacle> poles = KnownPoles(input_);
  ASSERT_EQ(poles.size(), 1u);
  EXPECT_TRUE(HasPoleAt(poles, {28.0, 10.0}));
  // 2.4 m off is beyond a 2 m neighbourhood: a pole again.
  params_.same_balloon_as_target_m = 2.0;
  EXPECT_TRUE(HasPoleAt(KnownPoles(input_), {22.0, 11.3}));
}

TEST_F(KnownPolesTest, APoppedBeliefNearTheTargetStaysAPoleAndStandsBareUpwind) {
  world_.Find(2)->popped = true;
  input_.approaching = true;
  input_.downwind_W = Eigen::Vector2d::UnitX();
  const std::vector<control::PoleObstacle> poles = KnownPoles(input_);
  // Its place and the line upwind (-x) every 0.75 m out to 2.25 m; belief 3 unpopped: one.
  EXPECT_TRUE(HasPoleAt(poles, {22.0, 11.3}));
  EXPECT_TRUE(HasPoleAt(poles, {21.25, 11.3}));
  EXPECT_TRUE(HasPoleAt(poles, {19.75, 11.3}));
  EXPECT_EQ(poles.size(), 5u);
}

TEST_F(KnownPolesTest, ABarePoleIsKeptFromUpToItsFullHeightAboveTheGround) {
  // Belief 2 seen at 2.3 m, leaning: popped, its pole springs up to its full length, as high
  // as the rules' highest balloon (5 m, when set), above the ground where the estimate puts it.
  world_.Find(2)->popped = true;
  input_.downwind_W = Eigen::Vector2d::UnitX();
  input_.ground_z_W = -0.4;
  // Off by default: the seen top.
  EXPECT_DOUBLE_EQ(KnownPoles(input_)[1].top_z_m, 2.3 + 0.225);
  params_.bare_pole_height_m = 5.0;
  for (const control::PoleObstacle& pole : KnownPoles(input_)) {
    const bool bare = std::abs(pole.p_W.y() - 11.3) < 1e-9;
    EXPECT_DOUBLE_EQ(pole.top_z_m, bare                  ? -0.4 + 5.0
                                   : pole.p_W.x() < 25.0 ? 2.725
                                                         : 3.225)
        << pole.p_W.transpose();
  }
  // A balloon seen higher than that keeps its seen top.
  params_.bare_pole_height_m = 2.0;
  EXPECT_DOUBLE_EQ(KnownPoles(input_)[1].top_z_m, 2.3 + 0.225);
}

TEST_F(KnownPolesTest, ClutterIsNoPoleButABeliefRefutedOnceWithinReachStandsBareUpwind) {
  // Refuted, the vehicle never nearer than 3.1 m (popped_unseen_reach_m 3): clutter further
  // off than it looked, no pole.
  world_.Find(2)->refuted = true;
  world_.NoteVehicleAt({22.0, 14.4, 4.0});
  input_.downwind_W = Eigen::Vector2d::UnitX();
  EXPECT_FALSE(HasPoleAt(KnownPoles(input_), {22.0, 11.3}));
  // Refuted after the vehicle came within reach: maybe a pop never confirmed, the depth
  // camera seeing the background where the balloon stood; its pole stands, bare, upwind.
  world_.NoteVehicleAt({22.0, 13.0, 4.0});
  EXPECT_DOUBLE_EQ(world_.Find(2)->closest_approach_m, 1.7);
  const std::vector<control::PoleObstacle> poles = KnownPoles(input_);
  EXPECT_TRUE(HasPoleAt(poles, {22.0, 11.3}));
  EXPECT_TRUE(HasPoleAt(poles, {19.75, 11.3}));
}

TEST_F(KnownPolesTest, ATeammatesSightingNobodyHereKnowsIsAPole) {
  input_.team_sighted_W = {{60.0, 30.0, 3.0}, {28.5, 10.0, 3.0}};
  const std::vector<control::PoleObstacle> poles = KnownPoles(input_);
  EXPECT_TRUE(HasPoleAt(poles, {60.0, 30.0}));
  EXPECT_FALSE(HasPoleAt(poles, {28.5, 10.0}));  // belief 3, seen from elsewhere
}

TEST_F(KnownPolesTest, APoleSeenLongAgoGetsTheDriftSinceAsExtraClearance) {
  // Seen at 1 s; at 101 s the estimate may have walked 0.02 m/sqrt(s) * sqrt(100 s) = 0.2 m.
  params_.position_drift_m_sqrt_s = 0.02;
  input_.now_s = 1.0;
  for (const control::PoleObstacle& pole : KnownPoles(input_)) {
    EXPECT_DOUBLE_EQ(pole.extra_clearance_m, 0.0);
  }
  input_.now_s = 101.0;
  for (const control::PoleObstacle& pole : KnownPoles(input_)) {
    EXPECT_NEAR(pole.extra_clearance_m, 0.2, 1e-12);
  }
  params_.position_drift_m_sqrt_s = 0.0;
  EXPECT_DOUBLE_EQ(KnownPoles(input_).front().extra_clearance_m, 0.0);
}

TEST_F(KnownPolesTest, ByDefaultNoDriftIsCounted) {
  input_.now_s = 500.0;
  EXPECT_DOUBLE_EQ(KnownPoles(input_).front().extra_clearance_m, 0.0);
}

TEST_F(KnownPolesTest, WithoutTheWorldOrTheParamsItSaysSo) {
  input_.params = nullptr;
  EXPECT_THROW(KnownPoles(input_), std::invalid_argument);
}

}  // namespace
}  // namespace talon::nodes
