// The mission leaves, each against a FakePlatform under a MissionRuntime (closed loop: the
// fake vehicle follows the command exactly) or against a MissionContext filled by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <string>

#include "fake_platform.hpp"
#include "mission_test_support.hpp"

namespace talon::nodes::test {
namespace {

using bt::NodeStatus;

// ---------------------------------------------------------------- closed loop, runtime ----

TEST(TakeOffLeaf, ClimbsAndSucceedsWithinTolerance) {
  // Given the vehicle on the ground at home, when TakeOff to 4 m runs, then every command
  // climbs (0 < vz <= climb speed) without drifting sideways, and it succeeds within 0.2 m.
  MissionHarness mission(
      "<TakeOff altitude_m=\"4\" climb_speed_m_s=\"1\" tolerance_m=\"0.2\" timeout_s=\"30\"/>");
  mission.platform().SetPose(Eigen::Vector3d(7.0, 20.0, 0.0));
  EXPECT_EQ(mission.RunFor(20.0), NodeStatus::kSuccess);
  EXPECT_NEAR(mission.platform().pose().p_WB.z(), 4.0, 0.2);
  ASSERT_GT(mission.platform().commands().size(), 4u);
  // The commands before the one sent on the finishing tick.
  const auto& commands = mission.platform().commands();
  for (std::size_t i = 0; i + 1 < commands.size(); ++i) {
    EXPECT_GT(commands[i].v_WB.z(), 0.0) << "command " << i;
    EXPECT_LE(commands[i].v_WB.z(), 1.0 + 1e-12) << "command " << i;
    EXPECT_NEAR(commands[i].v_WB.head<2>().norm(), 0.0, 1e-12) << "command " << i;
  }
  EXPECT_DOUBLE_EQ(commands.front().v_WB.z(), 1.0);  // 4 m to go: saturated at climb speed
}

TEST(LandLeaf, DescendsAndSucceedsOnTheGround) {
  MissionHarness mission("<Land descent_m_s=\"0.6\" settle_s=\"1.0\" timeout_s=\"60\"/>");
  mission.platform().SetPose(Eigen::Vector3d(7.0, 20.0, 2.0));
  EXPECT_EQ(mission.RunFor(30.0), NodeStatus::kSuccess);
  EXPECT_DOUBLE_EQ(mission.platform().pose().p_WB.z(), 0.0);
  EXPECT_LT(mission.platform().commands().front().v_WB.z(), 0.0);
  EXPECT_EQ(mission.runtime().counters().geofence_interventions, 0);
}

TEST(ReturnHomeLeaf, FliesTowardHomeAndSucceedsNearIt) {
  // Given the vehicle at (30, 25, 4) facing +x and home at (7, 20, 0), the goal is
  // (7, 20, 4): the first command points straight at it at the cruise speed (2 m/s; the
  // braking limit sqrt(2 * 1 * 23.5) is higher), turning clockwise toward the heading
  // (-167 degrees is the short way), and the leaf succeeds within 0.5 m of it.
  MissionHarness mission("<ReturnHome altitude_m=\"4\" speed_m_s=\"2\" tolerance_m=\"0.5\"/>");
  mission.platform().SetPose(Eigen::Vector3d(30.0, 25.0, 4.0));
  const Eigen::Vector3d p_W_goal(7.0, 20.0, 4.0);
  const Eigen::Vector3d to_goal = p_W_goal - Eigen::Vector3d(30.0, 25.0, 4.0);
  mission.runtime().Update();
  ASSERT_EQ(mission.platform().commands().size(), 1u);
  const control::VelocityCommand& first = mission.platform().commands().front();
  EXPECT_NEAR(first.v_WB.normalized().dot(to_goal.normalized()), 1.0, 1e-9);
  EXPECT_NEAR(first.v_WB.norm(), 2.0, 1e-9);
  EXPECT_LT(first.yaw_rate_rad_s, 0.0);
  EXPECT_EQ(mission.RunFor(60.0), NodeStatus::kSuccess);
  EXPECT_LE((mission.platform().pose().p_WB - p_W_goal).norm(), 0.5);
}

TEST(ReturnHomeLeaf, HoldsItsHeightOnItsOwnHoweverFarHomeIs) {
  // Seed 85 of the team scenario: 80 m from home and 2 m low, the straight line to the goal
  // asked 2 * 2 / 80 = 0.05 m/s of climb; the climb-rate estimate, 0.2 m/s off, made that a
  // descent and the UAV settled on the ground halfway home. Now the height error is flown
  // out at altitude_gain_per_s (1 per s) up to climb_speed_m_s (1 m/s), the horizontal part
  // at the cruise speed: 2 m low asks 1 m/s up, 0.3 m high 0.3 m/s down.
  MissionHarness low("<ReturnHome altitude_m=\"4\" speed_m_s=\"2\"/>");
  low.platform().SetPose(Eigen::Vector3d(87.0, 20.0, 2.0));
  low.runtime().Update();
  ASSERT_EQ(low.platform().commands().size(), 1u);
  const control::VelocityCommand& climb = low.platform().commands().front();
  EXPECT_NEAR(climb.v_WB.z(), 1.0, 1e-9);
  EXPECT_NEAR(climb.v_WB.head<2>().norm(), 2.0, 1e-9);
  EXPECT_LT(climb.v_WB.x(), 0.0);
  MissionHarness high("<ReturnHome altitude_m=\"4\" speed_m_s=\"2\" altitude_gain_per_s=\"1\"/>");
  high.platform().SetPose(Eigen::Vector3d(87.0, 20.0, 4.3));
  high.runtime().Update();
  EXPECT_NEAR(high.platform().commands().front().v_WB.z(), -0.3, 1e-9);
}

TEST(ReturnHomeLeaf, ByDefaultFliesHomeAboveEveryPole) {
  // altitude_m 5 by default: from the 4 m sweep height the 1 m error is flown out at
  // altitude_gain_per_s 1, 1 m/s up, while it heads home at the cruise speed.
  MissionHarness mission("<ReturnHome/>");
  mission.platform().SetPose(Eigen::Vector3d(60.0, 20.0, 4.0));
  mission.runtime().Update();
  ASSERT_EQ(mission.platform().commands().size(), 1u);
  EXPECT_NEAR(mission.platform().commands().front().v_WB.z(), 1.0, 1e-9);
}

TEST(MissionRuntimeWithFakePlatform, TheWorldModelTakesTheMissionsParameters) {
  MissionParams params;
  params.world_model.gate_m = 0.7;
  params.world_model.max_range_m = 9.0;
  MissionHarness mission("<TakeOff altitude_m=\"4\"/>", {}, params);
  EXPECT_EQ(mission.runtime().context().world_model().params().gate_m, 0.7);
  EXPECT_EQ(mission.runtime().context().world_model().params().max_range_m, 9.0);
}

TEST(MissionRuntimeWithFakePlatform, FliesByAFenceInsetByTheEstimatesMarginAndScoresTheOther) {
  // The default arena, 100 x 40 m, less the 1.5 m fence margin is scored; flown by on the
  // estimate, 0.3 m less again: x from 1.8 to 98.2.
  MissionParams params;
  params.fence_estimate_margin_m = 0.3;
  MissionHarness mission("<TakeOff altitude_m=\"4\"/>", {}, params);
  const control::ConvexPolygon& flown = mission.runtime().context().geofence().params().area;
  const control::ConvexPolygon scored = MissionRuntime::FenceFor(MissionSetup{}, params).area;
  EXPECT_NEAR(flown.SignedDistance_m(Eigen::Vector2d(98.2, 20.0)), 0.0, 1e-9);
  EXPECT_NEAR(scored.SignedDistance_m(Eigen::Vector2d(98.5, 20.0)), 0.0, 1e-9);
  params.fence_estimate_margin_m = -0.1;
  EXPECT_THROW(params.Validate(), std::invalid_argument);
}

TEST(MissionRuntimeWithFakePlatform, ProcessesEveryQueuedImage) {
  MissionHarness mission("<TakeOff altitude_m=\"4\"/>");
  mission.platform().QueueImage();
  mission.platform().QueueImage();
  mission.runtime().Update();
  EXPECT_EQ(mission.runtime().counters().frames, 2);
  EXPECT_EQ(mission.runtime().context().frame_count(), 2);
  EXPECT_TRUE(mission.runtime().context().world_model().balloons().empty());  // blank images
}

// A red balloon 5 m straight ahead of the fake camera, over a blue sky, and a depth image
// (212 x 120, 87 degrees across) that sees its near surface everywhere.
cv::Mat RedBalloonAhead() {
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(235, 190, 140));
  // The 0.225 m radius at 5 m subtends f * R / sqrt(L^2 - R^2) = 14.4 px (f = 320 px).
  cv::circle(image, cv::Point(320 * 16 - 8, 240 * 16 - 8), static_cast<int>(14.4 * 16),
             cv::Scalar(40, 35, 205), cv::FILLED, cv::LINE_AA, 4);
  return image;
}

TEST(MissionRuntimeWithFakePlatform, FusesTheDepthImageNearestInTimeWithinTheWindow) {
  const perception::CameraIntrinsics depth_intrinsics =
      perception::CameraIntrinsics::FromHorizontalFov(212, 120, 87.0 * std::numbers::pi / 180);
  const cv::Mat surface(120, 212, CV_32FC1, cv::Scalar(5.0f - 0.225f));
  MissionHarness mission("<TakeOff altitude_m=\"4\"/>");
  FakePlatform& platform = mission.platform();
  platform.SetPose({10.0, 20.0, 3.0});
  // A depth image 0.25 s before the colour image: outside the 0.1 s window, not fused.
  platform.SetTime(1.0);
  platform.QueueDepthImage(surface, depth_intrinsics, 1.0);
  platform.SetTime(1.25);
  platform.QueueImage(RedBalloonAhead());
  mission.runtime().Update();
  ASSERT_EQ(mission.runtime().counters().frames, 1);
  ASSERT_EQ(mission.runtime().context().estimates().size(), 1u) << "the balloon is detected";
  EXPECT_EQ(mission.runtime().counters().depth_fused, 0);
  // One 30 ms older than the next colour image and one 90 ms newer: the nearer one fuses.
  platform.SetTime(1.27);
  platform.QueueDepthImage(surface, depth_intrinsics, 1.27);
  platform.SetTime(1.30);
  platform.QueueImage(RedBalloonAhead());
  platform.SetTime(1.39);
  platform.QueueDepthImage(cv::Mat::zeros(120, 212, CV_32FC1), depth_intrinsics, 1.39);
  mission.runtime().Update();
  EXPECT_EQ(mission.runtime().counters().depth_fused, 1);
  const perception::BalloonEstimate& estimate = mission.runtime().context().estimates().at(0);
  EXPECT_TRUE(estimate.depth_fused);
  // The drawn disc's size-based range is off; the depth reading pulls the fused one to 5 m.
  EXPECT_LT(std::abs(estimate.range_m - 5.0), std::abs(estimate.vision_range_m - 5.0));
}

TEST(MissionRuntimeWithFakePlatform, WhenTheCameraStopsNothingStaysInViewPastMaxViewAge) {
  MissionHarness mission("<TakeOff altitude_m=\"4\"/>");
  FakePlatform& platform = mission.platform();
  platform.SetPose({10.0, 20.0, 3.0});
  double t_s = 1.0;
  for (int k = 0; k < 12; ++k, t_s += 1.0 / 30.0) {
    platform.SetTime(t_s);
    platform.QueueImage(RedBalloonAhead());
    mission.runtime().Update();
  }
  const auto in_view = [&] {
    int count = 0;
    for (const BelievedBalloon& belief : mission.runtime().context().world_model().balloons())
      count += belief.in_view ? 1 : 0;
    return count;
  };
  ASSERT_EQ(in_view(), 1) << "the balloon is believed and in view";
  const double last_frame_s = t_s - 1.0 / 30.0;
  const std::int64_t frames = mission.runtime().context().frame_count();
  // then, the camera silent, the view holds for max_view_age_s (0.25 s) and lapses after it
  platform.SetTime(last_frame_s + 0.2);
  mission.runtime().Update();
  EXPECT_EQ(in_view(), 1);
  platform.SetTime(last_frame_s + 0.3);
  mission.runtime().Update();
  EXPECT_EQ(in_view(), 0);
  EXPECT_TRUE(mission.runtime().context().estimates().empty());
  EXPECT_EQ(mission.runtime().context().world_model().balloons().size(), 1u) << "still believed";
  EXPECT_EQ(mission.runtime().context().frame_count(), frames) << "no frame was made up";
}

// ------------------------------------------------------------- hand-filled context ----

class LeafTest : public MissionContextTest {};

TEST_F(LeafTest, TakeOffFailsAfterTheTimeout) {
  SetPose(Eigen::Vector3d(7.0, 20.0, 0.0), 0.0, 0.0);
  Load("<TakeOff altitude_m=\"4\" timeout_s=\"2\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(1.9), NodeStatus::kRunning);
  EXPECT_EQ(Tick(2.0), NodeStatus::kFailure);
  EXPECT_FALSE(tree_->last_error().has_value());  // an outcome, not a fault
}

TEST_F(LeafTest, LandSucceedsAfterSettleStillBelowTouchdown) {
  // tick  t     pose                 Land
  //  1    0.0   z 0.5, still         RUNNING (still since 0.0), commands down at 0.3 m/s
  //  2    0.5   z 0.5, still         RUNNING
  //  3    0.99  z 0.5, still         RUNNING
  //  4    1.0   z 0.5, still         SUCCESS (settle_s = 1 elapsed)
  SetPose(Eigen::Vector3d(7.0, 20.0, 0.5), 0.0, 0.0);
  Load("<Land descent_m_s=\"0.6\" touchdown_height_m=\"1.5\" settle_s=\"1.0\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  // Descent slows near the ground: -min(0.6, max(0.5 * 0.5, 0.3)).
  EXPECT_DOUBLE_EQ(context().TakeCommand().v_WB.z(), -0.3);
  EXPECT_EQ(Tick(0.5), NodeStatus::kRunning);
  EXPECT_EQ(Tick(0.99), NodeStatus::kRunning);
  EXPECT_EQ(Tick(1.0), NodeStatus::kSuccess);
}

TEST_F(LeafTest, LandRestartsTheSettleTimerWhenTheVehicleMoves) {
  SetPose(Eigen::Vector3d(7.0, 20.0, 0.5), 0.0, 0.0);
  Load("<Land settle_s=\"1.0\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  SetPose(Eigen::Vector3d(7.0, 20.0, 0.5), 0.0, 0.5, Eigen::Vector3d(0.0, 0.0, -0.3));
  EXPECT_EQ(Tick(0.5), NodeStatus::kRunning);
  SetPose(Eigen::Vector3d(7.0, 20.0, 0.4), 0.0, 0.6);
  EXPECT_EQ(Tick(0.6), NodeStatus::kRunning);
  EXPECT_EQ(Tick(1.5), NodeStatus::kRunning);  // 1.0 s since 0.0, but only 0.9 s still
  EXPECT_EQ(Tick(1.6), NodeStatus::kSuccess);
}

TEST_F(LeafTest, LandDoesNotSucceedHoveringAboveTouchdownHeight) {
  SetPose(Eigen::Vector3d(7.0, 20.0, 3.0), 0.0, 0.0);
  Load("<Land touchdown_height_m=\"1.5\" settle_s=\"1.0\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(5.0), NodeStatus::kRunning);
}

TEST_F(LeafTest, LandOnTheGroundCountsWhenTheGnssBiasHasLiftedTheEstimatePastTouchdown) {
  // given a mission that started on the ground with the estimate reading 0.9 m there, whose
  // GNSS bias has since walked up by 0.9 m: on the ground again it reads 1.8 m, above the
  // 1.5 m touchdown_height_m but within touchdown_rise_m 1.2 of its first reading
  pose_ = LevelPose(Eigen::Vector3d(5.0, 20.0, 0.9), 0.0, 0.0);
  UseSetup(MissionSetup{});  // a new mission, starting there
  SetPose(Eigen::Vector3d(7.0, 20.0, 1.8), 0.0, 0.0);
  Load("<Land touchdown_height_m=\"1.5\" touchdown_rise_m=\"1.2\" settle_s=\"1.0\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(1.0), NodeStatus::kSuccess);
  // and with no allowance for the walk it would have waited on
  pose_ = LevelPose(Eigen::Vector3d(5.0, 20.0, 0.9), 0.0, 0.0);
  UseSetup(MissionSetup{});  // a new mission, starting there
  SetPose(Eigen::Vector3d(7.0, 20.0, 1.8), 0.0, 0.0);
  Load("<Land touchdown_height_m=\"1.5\" touchdown_rise_m=\"0\" settle_s=\"1.0\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(5.0), NodeStatus::kRunning);
}

TEST_F(LeafTest, LandStillInTheAirIsNotLandedWhateverTheStart) {
  // given a mission that started on the ground at 0.3 m, hovering still at 3 m (a descent
  // that does not take, say blocked): 2.7 m above its start is not the ground
  pose_ = LevelPose(Eigen::Vector3d(5.0, 20.0, 0.3), 0.0, 0.0);
  UseSetup(MissionSetup{});  // a new mission, starting there
  SetPose(Eigen::Vector3d(7.0, 20.0, 3.0), 0.0, 0.0);
  Load("<Land touchdown_height_m=\"1.5\" settle_s=\"1.0\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(5.0), NodeStatus::kRunning);
}

TEST_F(LeafTest, SelectTargetWritesTheNearestInViewAndFailsWithNone) {
  // Two balloons ahead: the first seen at about 9 m, the second at about 5.1 m.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(19.0, 20.5, 3.0), 1), Seen(Eigen::Vector3d(15.0, 19.0, 3.0), 2)});
  ASSERT_EQ(context().world_model().balloons().size(), 2u);
  ASSERT_GT(Belief(1).range_m, Belief(2).range_m);
  Load("<SelectTarget target=\"{target}\" min_consecutive=\"1\" max_attempts=\"6\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  EXPECT_EQ(tree_->root_blackboard().Get<int>("target"), 2);
  EXPECT_EQ(context().current_target(), 2);
  // Nothing in view in the next frame: FAILURE, and the board keeps the old value.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.1);
  Frame({});
  EXPECT_EQ(Tick(0.1), NodeStatus::kFailure);
  EXPECT_FALSE(tree_->last_error().has_value());
}

TEST_F(LeafTest, SelectTargetSkipsABalloonApproachedTooOften) {
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(19.0, 20.5, 3.0), 1), Seen(Eigen::Vector3d(15.0, 19.0, 3.0), 2)});
  context().world_model().Find(2)->attempts = 2;
  Load(
      "<SelectTarget target=\"{target}\" min_consecutive=\"1\" max_attempts=\"2\" "
      "verify_beyond_m=\"20\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  EXPECT_EQ(tree_->root_blackboard().Get<int>("target"), 1);
}

TEST_F(LeafTest, SelectTargetSkipsABalloonTheDepthCameraRefuted) {
  // The nearer round thing is clutter further off (its belief refuted): the far one is chosen.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(19.0, 20.5, 3.0), 1), Seen(Eigen::Vector3d(15.0, 19.0, 3.0), 2)});
  context().world_model().Find(2)->refuted = true;
  Load(
      "<SelectTarget target=\"{target}\" min_consecutive=\"1\" max_attempts=\"6\" "
      "verify_beyond_m=\"20\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  EXPECT_EQ(tree_->root_blackboard().Get<int>("target"), 1);
}

TEST_F(LeafTest, AFarBalloonCountsOnlyOnceItsPlaceIsVerified) {
  // One balloon about 9 m off, seen from one place: beyond verify_beyond_m (8) and not yet
  // verified, neither BalloonInView nor SelectTarget takes it; once its place is verified
  // (the depth camera agreed, or parallax) both do, and within 8 m it counts unverified.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(19.0, 20.5, 3.0), 1)});
  ASSERT_FALSE(Belief(1).verified);
  Load("<BalloonInView min_consecutive=\"1\" verify_beyond_m=\"8\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
  Load("<SelectTarget target=\"{target}\" min_consecutive=\"1\" verify_beyond_m=\"8\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
  context().world_model().Find(1)->verified = true;
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  Load("<BalloonInView min_consecutive=\"1\" verify_beyond_m=\"8\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  context().world_model().Find(1)->verified = false;
  Load("<BalloonInView min_consecutive=\"1\" verify_beyond_m=\"10\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  // A range that is not positive is refused: written in the tree, while it loads; read from
  // the blackboard, when ticked (the tree reports the fault and fails).
  EXPECT_THROW(Load("<BalloonInView min_consecutive=\"1\" verify_beyond_m=\"0\"/>"), bt::LoadError);
  Load("<BalloonInView min_consecutive=\"1\" verify_beyond_m=\"{verify_beyond_m}\"/>");
  tree_->root_blackboard().Set("verify_beyond_m", 0.0);
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
  ASSERT_TRUE(tree_->last_error().has_value());
  EXPECT_NE(tree_->last_error()->message.find("must be > 0, got 0"), std::string::npos)
      << tree_->last_error()->message;
}

TEST_F(LeafTest, ChangeCourseAndApproachFailAtOnceForARefutedTarget) {
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(19.0, 20.0, 3.0), 1)});
  context().world_model().Find(1)->refuted = true;
  Load("<ChangeCourse target=\"1\" range_m=\"8.0\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
  Load("<ApproachWhileInFrame target=\"1\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
}

TEST_F(LeafTest, MarkPoppedMarksTheTarget) {
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(15.0, 20.0, 3.0), 1), Seen(Eigen::Vector3d(15.0, 24.0, 3.0), 2)});
  context().SetCurrentTarget(1);
  Load("<MarkPopped target=\"1\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  EXPECT_TRUE(Belief(1).popped);
  EXPECT_FALSE(Belief(2).popped);
  EXPECT_EQ(context().current_target(), std::nullopt);
  EXPECT_EQ(context().world_model().RemainingCount(), 1);
}

TEST_F(LeafTest, APoppedTargetIsABalloonEvenIfItsLastTrackWasRefuted) {
  // After the pop the depth camera sees the background where it stood, which can refute the
  // track still on it; popped, it is a balloon (its bare pole stands), not clutter.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(15.0, 20.0, 3.0), 1)});
  context().world_model().Find(1)->refuted = true;
  Load("<MarkPopped target=\"1\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  EXPECT_TRUE(Belief(1).popped);
  EXPECT_FALSE(Belief(1).refuted);
}

TEST_F(LeafTest, MarkPoppedOfAnUnknownIdIsAFaultNamingIt) {
  Load("<MarkPopped target=\"9\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
  ASSERT_TRUE(tree_->last_error().has_value());
  EXPECT_NE(tree_->last_error()->message.find("no balloon with id 9"), std::string::npos)
      << tree_->last_error()->message;
}

TEST_F(LeafTest, BalloonsRemainingFlipsWhenTheExpectedNumberIsPopped) {
  MissionSetup setup;
  setup.balloons_expected = 2;
  UseSetup(setup);
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(15.0, 16.0, 3.0), 1), Seen(Eigen::Vector3d(15.0, 20.0, 3.0), 2),
         Seen(Eigen::Vector3d(15.0, 24.0, 3.0), 3)});
  ASSERT_EQ(context().world_model().balloons().size(), 3u);
  Load("<BalloonsRemaining/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  context().world_model().Find(1)->popped = true;
  EXPECT_EQ(Tick(0.1), NodeStatus::kSuccess);
  context().world_model().Find(3)->popped = true;
  EXPECT_EQ(Tick(0.2), NodeStatus::kFailure);
}

TEST_F(LeafTest, TimeRemainingComparesWithTheTimeLimit) {
  MissionSetup setup;
  setup.time_limit_s = 100.0;
  UseSetup(setup);
  Load("<TimeRemaining min_remaining_s=\"30\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  EXPECT_EQ(Tick(69.9), NodeStatus::kSuccess);
  EXPECT_EQ(Tick(70.0), NodeStatus::kSuccess);  // exactly 30 s left
  EXPECT_EQ(Tick(70.1), NodeStatus::kFailure);
}

TEST_F(LeafTest, GeofenceOkIsFailureOutsideTheFence) {
  // The fence is the 100 x 40 m arena less 1.5 m, from -1 m to 18 m (2 m under the nets).
  Load("<GeofenceOK/>");
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
  SetPose(Eigen::Vector3d(1.0, 20.0, 3.0), 0.0, 0.1);
  EXPECT_EQ(Tick(0.1), NodeStatus::kFailure);
  SetPose(Eigen::Vector3d(10.0, 39.0, 3.0), 0.0, 0.2);
  EXPECT_EQ(Tick(0.2), NodeStatus::kFailure);
  SetPose(Eigen::Vector3d(10.0, 20.0, 18.5), 0.0, 0.3);
  EXPECT_EQ(Tick(0.3), NodeStatus::kFailure);
  SetPose(Eigen::Vector3d(2.0, 20.0, 17.5), 0.0, 0.4);
  EXPECT_EQ(Tick(0.4), NodeStatus::kSuccess);
}

TEST_F(LeafTest, AlignToTargetTurnsClockwiseToATargetRightOfCentre) {
  // A balloon 6 m ahead and 1 m to the right: its pixel is fx / 6 right of centre, a bearing
  // error of -atan(1 / 6) (clockwise), so the yaw rate is 1.5 * that (YawController's gain,
  // under its 1 rad/s limit) and the vehicle holds still.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  const Eigen::Vector3d p_WT(16.0, 19.0, 3.0);
  Frame({Seen(p_WT, 1)});
  ASSERT_GT(Belief(1).pixel_px.x(), context().camera().intrinsics().cx_px);
  Load("<AlignToTarget target=\"1\" tolerance_deg=\"5\" timeout_s=\"10\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  const control::VelocityCommand command = context().TakeCommand();
  EXPECT_LT(command.yaw_rate_rad_s, 0.0);
  EXPECT_NEAR(command.yaw_rate_rad_s, -1.5 * std::atan(1.0 / 6.0), 1e-9);
  EXPECT_EQ(command.v_WB, Eigen::Vector3d::Zero());
  EXPECT_EQ(context().current_target(), 1);
  // Turned to face it, the pixel is at the centre: SUCCESS.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), std::atan2(-1.0, 6.0), 0.1);
  Frame({Seen(p_WT, 1)});
  EXPECT_EQ(Tick(0.1), NodeStatus::kSuccess);
}

TEST_F(LeafTest, AlignToTargetUndoesTheLensDistortion) {
  // given a barrel-distorted lens, which images a balloon 2 m right at 6 m nearer the centre
  // than a pinhole would
  description_.forward_camera.distortion = {.k1 = -0.12, .k2 = 0.03, .p1 = 5e-4, .p2 = 5e-4};
  UseSetup(MissionSetup{});
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(16.0, 18.0, 3.0), 1)});
  const perception::CameraIntrinsics& k = context().camera().intrinsics();
  ASSERT_LT(Belief(1).pixel_px.x() - k.cx_px, k.fx_px * 2.0 / 6.0 - 1.0);
  // then the bearing is still the true one, -atan(2 / 6)
  Load("<AlignToTarget target=\"1\" tolerance_deg=\"5\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_NEAR(context().TakeCommand().yaw_rate_rad_s, -1.5 * std::atan(2.0 / 6.0), 1e-6);
}

TEST_F(LeafTest, AlignToTargetTurnsCounterClockwiseToATargetLeftOfCentre) {
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(16.0, 21.0, 3.0), 1)});
  Load("<AlignToTarget target=\"1\" tolerance_deg=\"5\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_NEAR(context().TakeCommand().yaw_rate_rad_s, 1.5 * std::atan(1.0 / 6.0), 1e-9);
}

TEST_F(LeafTest, AlignToTargetSucceedsInsideTheTolerance) {
  // Bearing atan(0.4 / 8) = 2.9 degrees, under 5: SUCCESS at once.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(18.0, 19.6, 3.0), 1)});
  Load("<AlignToTarget target=\"1\" tolerance_deg=\"5\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
}

TEST_F(LeafTest, AlignToTargetKeepsTurningOutsideTheTolerance) {
  // Bearing atan(0.8 / 8) = 5.7 degrees, over 5: RUNNING.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(18.0, 20.8, 3.0), 1)});
  Load("<AlignToTarget target=\"1\" tolerance_deg=\"5\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_GT(context().TakeCommand().yaw_rate_rad_s, 0.0);
}

TEST_F(LeafTest, AlignToTargetFailsAfterTheTimeoutWithTheTargetOutOfView) {
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(16.0, 20.0, 3.0), 1)});
  Frame({});
  Load("<AlignToTarget target=\"1\" timeout_s=\"2\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Tick(2.0), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(), "the target is not in view");
}

TEST_F(LeafTest, ApproachCountsAnAttemptAndFailsWhenLostFar) {
  // tick  t    frame                       Approach
  //  1    0.0  balloon 8 m ahead           RUNNING: attempt 1 recorded, flies at 2 m/s
  //  2    0.1  nothing                     RUNNING: lost 0.1 s < 0.3 s, keeps the command
  //  3    0.3  nothing                     FAILURE: lost 0.3 s at 8 m > close_range_m 3
  //  4    0.4  balloon again               RUNNING: attempt 2
  // The spike (at the body origin here) is aimed aim_above_m = 0.2 m over the centre: the
  // ray to (8, 0, 0.2) in the body.
  const Eigen::Vector3d p_WT(18.0, 20.0, 3.0);
  const std::string approach =
      "<ApproachWhileInFrame target=\"1\" speed_m_s=\"2\" close_range_m=\"3\" "
      "pass_range_m=\"1.5\" aim_above_m=\"0.2\" lost_timeout_s=\"0.3\" timeout_s=\"25\"/>";
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(p_WT, 1)});
  Load(approach);
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(Belief(1).attempts, 1);
  ASSERT_EQ(context().approaches().size(), 1u);
  EXPECT_EQ(context().approaches()[0].target_id, 1);
  EXPECT_EQ(context().approaches()[0].p_W_target, Belief(1).p_W);
  EXPECT_EQ(context().current_target(), 1);
  EXPECT_TRUE(context().approaching());
  const control::VelocityCommand first = context().TakeCommand();
  EXPECT_NEAR(first.v_WB.normalized().dot(Eigen::Vector3d(8.0, 0.0, 0.2).normalized()), 1.0, 1e-9);
  EXPECT_NEAR(first.v_WB.norm(), 2.0, 1e-9);

  SetPose(Eigen::Vector3d(10.2, 20.0, 3.0), 0.0, 0.1);
  Frame({});
  EXPECT_EQ(Tick(0.1), NodeStatus::kRunning);
  EXPECT_EQ(context().TakeCommand().v_WB, first.v_WB);
  SetPose(Eigen::Vector3d(10.6, 20.0, 3.0), 0.0, 0.3);
  EXPECT_EQ(Tick(0.3), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(), "lost the target at 8.0 m");
  EXPECT_FALSE(tree_->last_error().has_value());

  SetPose(Eigen::Vector3d(10.6, 20.0, 3.0), 0.0, 0.4);
  Frame({Seen(p_WT, 1)});
  EXPECT_EQ(Tick(0.4), NodeStatus::kRunning);
  EXPECT_EQ(Belief(1).attempts, 2);
  EXPECT_EQ(context().approaches().size(), 2u);
}

TEST_F(LeafTest, ApproachSucceedsWhenLostWithinCloseRangeAndBacksOff) {
  // Lost at 2.5 m (inside close_range_m 3, outside pass_range_m 1.5): over on the first frame
  // without it, not waiting for lost_timeout_s. It climbs at 1 m/s and backs off at 0.5 m/s
  // against the way the vehicle was moving (+x), and keeps to that for retreat_s (1 s) however
  // the vehicle moves meanwhile, then succeeds.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(12.5, 20.0, 3.0), 1)});
  Load(
      "<ApproachWhileInFrame target=\"1\" close_range_m=\"3\" pass_range_m=\"1.5\" "
      "lost_timeout_s=\"0.3\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_GT(context().TakeCommand().v_WB.x(), 0.0);
  SetPose(Eigen::Vector3d(10.1, 20.0, 3.0), 0.0, 0.1, Eigen::Vector3d(1.0, 0.0, 0.0));
  Frame({});
  EXPECT_EQ(Tick(0.1), NodeStatus::kRunning);
  const control::VelocityCommand retreat = context().TakeCommand();
  EXPECT_LT((retreat.v_WB - Eigen::Vector3d(-0.5, 0.0, 1.0)).norm(), 1e-12);
  SetPose(Eigen::Vector3d(10.1, 20.0, 3.3), 0.0, 0.6, Eigen::Vector3d(-0.4, 0.2, 0.8));
  Frame({Seen(Eigen::Vector3d(12.5, 20.0, 3.0), 1)});
  EXPECT_EQ(Tick(0.6), NodeStatus::kRunning);
  EXPECT_LT((context().TakeCommand().v_WB - retreat.v_WB).norm(), 1e-12);
  EXPECT_EQ(Tick(1.1), NodeStatus::kSuccess);
  EXPECT_EQ(Belief(1).attempts, 1);
}

TEST_F(LeafTest, ApproachSucceedsAtPassRange) {
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(11.2, 20.0, 3.0), 1)});
  Load("<ApproachWhileInFrame target=\"1\" pass_range_m=\"1.5\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);  // the retreat
  EXPECT_EQ(Tick(0.99), NodeStatus::kRunning);
  EXPECT_EQ(Tick(1.0), NodeStatus::kSuccess);
  EXPECT_EQ(Belief(1).attempts, 1);
}

TEST_F(LeafTest, ApproachWithoutRetreatTimeSucceedsOnTheTickItEnds) {
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(11.2, 20.0, 3.0), 1)});
  Load("<ApproachWhileInFrame target=\"1\" pass_range_m=\"1.5\" retreat_s=\"0\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kSuccess);
}

TEST_F(LeafTest, ApproachStopsPushingABalloonThatStaysAtContactRange) {
  // 1.8 m off (inside contact_range_m 2, outside pass_range_m 1.5) and not bursting, as a
  // balloon swaying away from the tip does: still RUNNING at 0.3 s, SUCCESS with the retreat
  // at max_push_s 0.4.
  const Eigen::Vector3d p_WT(11.8, 20.0, 3.0);
  Load(
      "<ApproachWhileInFrame target=\"1\" pass_range_m=\"1.5\" contact_range_m=\"2.0\" "
      "max_push_s=\"0.4\"/>");
  for (int k = 0; k <= 3; ++k) {
    const double t = 0.1 * k;
    SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, t, Eigen::Vector3d(0.8, 0.0, 0.0));
    Frame({Seen(p_WT, 1)});
    EXPECT_EQ(Tick(t), NodeStatus::kRunning) << "t " << t;
    EXPECT_GT(context().TakeCommand().v_WB.x(), 0.0);
  }
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.4, Eigen::Vector3d(0.8, 0.0, 0.0));
  Frame({Seen(p_WT, 1)});
  EXPECT_EQ(Tick(0.4), NodeStatus::kRunning);
  EXPECT_LT((context().TakeCommand().v_WB - Eigen::Vector3d(-0.5, 0.0, 1.0)).norm(), 1e-12);
  EXPECT_EQ(Tick(1.4), NodeStatus::kSuccess);
  EXPECT_EQ(Belief(1).attempts, 1);
}

TEST_F(LeafTest, ApproachKeepsAboveThePoleTopOfTheHighestCloseSighting) {
  // Seen 3 m ahead at 3.0 m, then sunk to 2.5 m (a pole bent by the push): the guidance
  // would dive after it, but the floor is 3.0 - 0.12 = 2.88 m. At 2.83 m, 0.05 m under it,
  // the climb is 0.05 / 0.12 of retreat_climb_m_s; at 2.70 m, more than 0.12 under, all of it.
  const std::string approach =
      "<ApproachWhileInFrame target=\"1\" max_below_centre_m=\"0.12\" floor_range_m=\"5\" "
      "retreat_climb_m_s=\"1.0\" contact_range_m=\"1.0\" pass_range_m=\"0.5\"/>";
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.5), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(13.0, 20.0, 3.0), 1)});
  Load(approach);
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_LT(context().TakeCommand().v_WB.z(), 0.0);  // above the floor the guidance rules
  SetPose(Eigen::Vector3d(10.0, 20.0, 2.83), 0.0, 0.1);
  Frame({Seen(Eigen::Vector3d(13.0, 20.0, 2.5), 1)});
  EXPECT_EQ(Tick(0.1), NodeStatus::kRunning);
  ASSERT_GT(Belief(1).p_W.z(), 2.5 - 1e-9);
  ASSERT_LT(Belief(1).p_W.z(), 3.0);
  EXPECT_NEAR(context().TakeCommand().v_WB.z(), 0.05 / 0.12, 1e-6);
  SetPose(Eigen::Vector3d(10.0, 20.0, 2.70), 0.0, 0.2);
  Frame({Seen(Eigen::Vector3d(13.0, 20.0, 2.5), 1)});
  EXPECT_EQ(Tick(0.2), NodeStatus::kRunning);
  EXPECT_NEAR(context().TakeCommand().v_WB.z(), 1.0, 1e-9);
}

TEST_F(LeafTest, ApproachHasNoFloorFarFromTheTarget) {
  // 10 m off, outside floor_range_m: a lower balloon is dived for.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.5), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(20.0, 20.0, 2.5), 1)});
  Load("<ApproachWhileInFrame target=\"1\" floor_range_m=\"5\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning) << tree_->root().failure_reason();
  EXPECT_LT(context().TakeCommand().v_WB.z(), 0.0);
}

TEST_F(LeafTest, ApproachFailsAtOnceWithTheTargetOutOfView) {
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(16.0, 20.0, 3.0), 1)});
  Frame({});
  Load("<ApproachWhileInFrame target=\"1\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
  EXPECT_EQ(Belief(1).attempts, 0);
  EXPECT_TRUE(context().approaches().empty());
}

class ConfirmPoppedTest : public LeafTest {
 protected:
  // The balloon was at (16, 20, 3); its approach brought the tip (the test airframe's is at
  // its body origin) within 0.3 m of it, and the vehicle has backed off to 6 m short of it.
  const Eigen::Vector3d p_WT_{16.0, 20.0, 3.0};
  void SetUp() override {
    SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
    Frame({Seen(p_WT_, 1)});
    context().RecordApproach(1, p_WT_);
    SetPose(Eigen::Vector3d(15.7, 20.0, 3.0), 0.0, 0.0);
    SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
    Load("<ConfirmPopped target=\"1\" frames=\"5\" max_seen_frames=\"2\" timeout_s=\"8\"/>");
  }
  /// A frame at t facing yaw_rad, with the balloon in it or not, then a tick.
  NodeStatus FrameAndTick(double t, bool balloon_there, double yaw_rad = 0.0) {
    SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), yaw_rad, t);
    if (balloon_there) {
      Frame({Seen(p_WT_, 1)});
    } else {
      Frame({});
    }
    return Tick(t);
  }
  /// Up to five frames 0.1 s apart after t0, each holding `estimate` (seen from the start
  /// pose), ticking after each: the first status that is not RUNNING, or RUNNING.
  NodeStatus FiveFramesOf(const perception::BalloonEstimate& estimate, double t0) {
    NodeStatus status = NodeStatus::kRunning;
    for (int k = 1; k <= 5 && status == NodeStatus::kRunning; ++k) {
      const double t = t0 + 0.1 * k;
      SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, t);
      Frame({estimate});
      status = Tick(t);
    }
    return status;
  }
};

TEST_F(ConfirmPoppedTest, SucceedsWhenTheSpotIsInViewWithNoBalloonForFrames) {
  // tick  t    frame           looked  seen  ConfirmPopped
  //  0    0.0  (none new)      0       0     RUNNING
  //  1-4  0.k  empty           k       0     RUNNING
  //  5    0.5  empty           5       0     SUCCESS
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  for (int k = 1; k <= 4; ++k) {
    EXPECT_EQ(FrameAndTick(0.1 * k, false), NodeStatus::kRunning) << "frame " << k;
  }
  EXPECT_EQ(FrameAndTick(0.5, false), NodeStatus::kSuccess);
}

TEST_F(ConfirmPoppedTest, ATargetTheTipNeverCameNearHasNothingToConfirm) {
  // Given: a second sighting, 3 m to the side of the first, approached from the vehicle's
  // spot 6.7 m off and lost from the view at once (a ghost, or clutter lost against the
  // ground), the tip never nearer.
  Frame({Seen(p_WT_, 1), Seen(Eigen::Vector3d(16.0, 23.0, 3.0), 2)});
  context().RecordApproach(2, Belief(2).p_W);
  EXPECT_NEAR(context().TipMissSinceApproach_m(2), std::hypot(6.0, 3.0), 1e-9);
  // The first balloon's approach is over: this one's path is not its.
  EXPECT_EQ(context().TipMissSinceApproach_m(1), std::numeric_limits<double>::infinity());
  Frame({});
  // Then: confirming its spot empty fails at once, whatever the frames would show, naming why.
  Load("<ConfirmPopped target=\"2\" frames=\"5\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(),
            "the spike's tip never came within 0.70 m of the target (closest 6.71 m)");
  // And: once the tip has passed within reach (between two poses 1 m apart), the same spot
  // is watched as any other.
  SetPose(Eigen::Vector3d(15.5, 22.5, 3.0), 0.0, 0.1);
  SetPose(Eigen::Vector3d(16.5, 22.5, 3.0), 0.0, 0.15);
  EXPECT_NEAR(context().TipMissSinceApproach_m(2), 0.5, 1e-9);
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.2);
  Load("<ConfirmPopped target=\"2\" frames=\"5\"/>");
  EXPECT_EQ(Tick(0.2), NodeStatus::kRunning) << tree_->root().failure_reason();
}

TEST_F(ConfirmPoppedTest, EachApproachIsJudgedByItsOwnPath) {
  // The fixture's approach came within 0.3 m and missed; a second one begins from 6 m off and
  // the balloon drops out of the view before the tip is near: no pop to confirm.
  context().RecordApproach(1, p_WT_);
  EXPECT_NEAR(context().TipMissSinceApproach_m(1), 6.0, 1e-9);
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
}

TEST_F(ConfirmPoppedTest, TheTipsReachIsAPort) {
  // The fixture's attack brought the tip within 0.3 m; asked for 0.2 m it is no pop.
  Load("<ConfirmPopped target=\"1\" frames=\"5\" max_tip_miss_m=\"0.2\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
  Load("<ConfirmPopped target=\"1\" frames=\"5\" max_tip_miss_m=\"0.31\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning) << tree_->root().failure_reason();
}

TEST_F(ConfirmPoppedTest, FailsWhenSeenInMoreThanMaxSeenFrames) {
  // Seen in frames 1, 2 (at most 2 allowed), then 3: FAILURE on the third.
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(FrameAndTick(0.1, true), NodeStatus::kRunning);
  EXPECT_EQ(FrameAndTick(0.2, true), NodeStatus::kRunning);
  EXPECT_EQ(FrameAndTick(0.3, true), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(), "a balloon is still there (seen in 3 of 3 frames)");
}

TEST_F(ConfirmPoppedTest, TwoSightingsOfFiveStillConfirm) {
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(FrameAndTick(0.1, true), NodeStatus::kRunning);
  EXPECT_EQ(FrameAndTick(0.2, false), NodeStatus::kRunning);
  EXPECT_EQ(FrameAndTick(0.3, true), NodeStatus::kRunning);
  EXPECT_EQ(FrameAndTick(0.4, false), NodeStatus::kRunning);
  EXPECT_EQ(FrameAndTick(0.5, false), NodeStatus::kSuccess);
}

TEST_F(ConfirmPoppedTest, ABalloonBelowTheSpotIsClutterNotTheTarget) {
  // A new track (not yet confirmed, so no belief takes it in) 0.3 m beside the spot: 0.8 m
  // below it (beyond gate_height_m 0.4) it is not the target, so five frames of it still
  // confirm; 0.3 m below, it is.
  const auto frames_with = [this](const Eigen::Vector3d& p_W_other, double t0) {
    perception::BalloonEstimate other = Seen(p_W_other, 7);
    other.confirmed = false;
    return FiveFramesOf(other, t0);
  };
  ASSERT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(frames_with(p_WT_ + Eigen::Vector3d(0.0, 0.3, -0.8), 0.0), NodeStatus::kSuccess);
  ASSERT_FALSE(Belief(1).in_view);
  Load("<ConfirmPopped target=\"1\" frames=\"5\" max_seen_frames=\"2\" timeout_s=\"8\"/>");
  ASSERT_EQ(Tick(1.0), NodeStatus::kRunning);
  EXPECT_EQ(frames_with(p_WT_ + Eigen::Vector3d(0.0, 0.3, -0.3), 1.0), NodeStatus::kFailure);
}

TEST_F(ConfirmPoppedTest, TheDepthCameraFindingTheBalloonAtTheSpotIsASighting) {
  // No detection at all (the colour detector dropped it), but the depth camera finds a surface
  // at the spot's 6 m: seen, three frames of it fail. A surface at 9 m (the net behind) or
  // none is no balloon; with use_depth false the reading is ignored.
  const auto frames_with_depth = [this](double surface_range_m, double t0) {
    NodeStatus status = NodeStatus::kRunning;
    for (int k = 1; k <= 5 && status == NodeStatus::kRunning; ++k) {
      const double t = t0 + 0.1 * k;
      SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, t);
      Frame({});
      context().SetTargetSpotDepth(MissionContext::SpotDepth{1, 6.0, surface_range_m});
      status = Tick(t);
    }
    return status;
  };
  ASSERT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(frames_with_depth(6.1, 0.0), NodeStatus::kFailure);
  const std::string confirm =
      "<ConfirmPopped target=\"1\" frames=\"5\" max_seen_frames=\"2\" timeout_s=\"8\"";
  for (const double far_m : {9.0, std::numeric_limits<double>::infinity()}) {
    Load(confirm + "/>");
    ASSERT_EQ(Tick(1.0), NodeStatus::kRunning);
    EXPECT_EQ(frames_with_depth(far_m, 1.0), NodeStatus::kSuccess) << far_m;
  }
  Load(confirm + " use_depth=\"false\"/>");
  ASSERT_EQ(Tick(2.0), NodeStatus::kRunning);
  EXPECT_EQ(frames_with_depth(6.1, 2.0), NodeStatus::kSuccess);
}

TEST_F(ConfirmPoppedTest, ASightingTheDepthCameraRefutesIsNotTheBalloon) {
  // The target's own track seen at the spot in every frame, but each time the depth camera
  // finds the surface there at 9 m, not at the 6 m the size gives (a larger thing beyond,
  // BalloonLocaliser::RefutedByDepth): no sighting, five frames confirm the pop. With
  // use_depth false the same frames are the balloon still there, and so are frames whose
  // depth had too few valid pixels to measure anything (refuting range infinite).
  double refuting_range_m = 9.0;
  const auto refuted_frames = [this, &refuting_range_m](double t0) {
    perception::BalloonEstimate refuted = Seen(p_WT_, 1);
    refuted.depth_refuted = true;
    refuted.depth_refuting_range_m = refuting_range_m;
    return FiveFramesOf(refuted, t0);
  };
  ASSERT_EQ(Tick(0.0), NodeStatus::kRunning);
  EXPECT_EQ(refuted_frames(0.0), NodeStatus::kSuccess) << tree_->root().failure_reason();
  Load("<ConfirmPopped target=\"1\" frames=\"5\" max_seen_frames=\"2\" use_depth=\"false\"/>");
  ASSERT_EQ(Tick(1.0), NodeStatus::kRunning);
  EXPECT_EQ(refuted_frames(1.0), NodeStatus::kFailure);
  refuting_range_m = std::numeric_limits<double>::infinity();
  Load("<ConfirmPopped target=\"1\" frames=\"5\" max_seen_frames=\"2\"/>");
  ASSERT_EQ(Tick(2.0), NodeStatus::kRunning);
  EXPECT_EQ(refuted_frames(2.0), NodeStatus::kFailure);
}

TEST_F(ConfirmPoppedTest, FramesWithTheSpotOutOfViewDoNotCount) {
  // Facing away (yaw pi), the spot is behind the camera: no frame counts, and it turns
  // toward the spot until the timeout.
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  for (int k = 1; k <= 6; ++k) {
    EXPECT_EQ(FrameAndTick(0.1 * k, false, std::numbers::pi), NodeStatus::kRunning);
  }
  EXPECT_NE(context().TakeCommand().yaw_rate_rad_s, 0.0);
  EXPECT_EQ(Tick(8.0), NodeStatus::kFailure);
}

TEST_F(LeafTest, RevisitFliesToTheStandOffOnItsSideAndSucceedsThereFacingTheBalloon) {
  // The balloon at (15, 20, 3), the vehicle 5 m west of it: the viewpoint is 4 m west of the
  // balloon (on the vehicle's side), height_above_m 0.5 over it, facing east.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.5), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(15.0, 20.0, 3.0), 1)});
  const Eigen::Vector3d p_W_belief = Belief(1).p_W;
  Load("<Revisit target=\"1\" standoff_m=\"4.0\" height_above_m=\"0.5\" timeout_s=\"25\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  const control::VelocityCommand toward = context().TakeCommand();
  EXPECT_GT(toward.v_WB.x(), 0.0) << "toward the viewpoint, east";
  const Eigen::Vector3d p_W_viewpoint(p_W_belief.x() - 4.0, p_W_belief.y(), p_W_belief.z() + 0.5);
  SetPose(p_W_viewpoint + Eigen::Vector3d(0.1, 0.0, 0.0), 0.0, 1.0);
  EXPECT_EQ(Tick(1.0), NodeStatus::kSuccess);
  EXPECT_EQ(context().current_target(), 1);
}

TEST_F(LeafTest, RevisitKeepsFlyingWhileAwayOrFacingElsewhereAndFailsAtTheTimeout) {
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.5), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(15.0, 20.0, 3.0), 1)});
  const Eigen::Vector3d p_W_belief = Belief(1).p_W;
  Load("<Revisit target=\"1\" timeout_s=\"5\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  // At the viewpoint but facing north: not yet arrived, and it turns (yaw rate) toward east.
  const Eigen::Vector3d p_W_viewpoint(p_W_belief.x() - 4.0, p_W_belief.y(), p_W_belief.z() + 0.5);
  SetPose(p_W_viewpoint, std::numbers::pi / 2.0, 1.0);
  EXPECT_EQ(Tick(1.0), NodeStatus::kRunning);
  EXPECT_LT(context().TakeCommand().yaw_rate_rad_s, 0.0);
  // Never there: FAILURE once timeout_s has passed, saying why.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.5), 0.0, 5.0);
  EXPECT_EQ(Tick(5.0), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(), "not at the viewpoint by the timeout");
}

TEST_F(LeafTest, BalloonInViewWantsMinConsecutiveFramesAndSkipsPoppedAndOverAttemptedOnes) {
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(15.0, 20.0, 3.0), 1)});
  Load("<BalloonInView min_consecutive=\"2\" max_attempts=\"3\"/>");
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure) << "seen in one frame of the two needed";
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.1);
  Frame({Seen(Eigen::Vector3d(15.0, 20.0, 3.0), 1)});
  EXPECT_EQ(Tick(0.1), NodeStatus::kSuccess);
  context().world_model().Find(1)->attempts = 3;
  EXPECT_EQ(Tick(0.1), NodeStatus::kFailure) << "approached max_attempts times";
  context().world_model().Find(1)->attempts = 0;
  context().world_model().Find(1)->popped = true;
  EXPECT_EQ(Tick(0.1), NodeStatus::kFailure) << "believed popped";
}

TEST_F(LeafTest, SelectRouteTargetTakesTheNearestBeliefInViewOrNotAndSkipsTheSpentOnes) {
  // Three beliefs, none in view by the time it runs: the nearest (2, about 5 m) is taken;
  // popped, then refuted, then approached max_attempts times, the next nearest is.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(19.0, 20.5, 3.0), 1), Seen(Eigen::Vector3d(15.0, 19.0, 3.0), 2),
         Seen(Eigen::Vector3d(17.0, 22.0, 3.0), 3)});
  ASSERT_EQ(context().world_model().balloons().size(), 3u);
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.1);
  Frame({});
  Load("<SelectRouteTarget target=\"{target}\" max_attempts=\"2\"/>");
  EXPECT_EQ(Tick(0.1), NodeStatus::kSuccess);
  EXPECT_EQ(tree_->root_blackboard().Get<int>("target"), 2);
  EXPECT_EQ(context().current_target(), 2);
  context().world_model().Find(2)->popped = true;
  EXPECT_EQ(Tick(0.2), NodeStatus::kSuccess);
  EXPECT_EQ(tree_->root_blackboard().Get<int>("target"), 3);
  context().world_model().Find(3)->refuted = true;
  EXPECT_EQ(Tick(0.3), NodeStatus::kSuccess);
  EXPECT_EQ(tree_->root_blackboard().Get<int>("target"), 1);
  context().world_model().Find(1)->attempts = 2;
  EXPECT_EQ(Tick(0.4), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(), "no balloon left on the route");
}

TEST_F(LeafTest, LeafWithoutAMissionFailsSayingItNeedsOne) {
  for (const char* body : {"<TakeOff/>", "<GeofenceOK/>", "<SelectTarget target=\"{t}\"/>"}) {
    Load(body, /*provide_context=*/false);
    EXPECT_EQ(Tick(0.0), NodeStatus::kFailure) << body;
    ASSERT_TRUE(tree_->last_error().has_value()) << body;
    EXPECT_NE(tree_->last_error()->message.find("needs a mission"), std::string::npos)
        << tree_->last_error()->message;
  }
}

}  // namespace
}  // namespace talon::nodes::test
