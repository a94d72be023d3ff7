// FlyThrough against the geometry of a straight line through the aim point: the tip's
// offset p_BS on the default airframe (1.75 m ahead), the frozen line's cross-track and
// height corrections nulled by arrival, the climb and overshoot measured along the line, and
// each abort gate with the figure it reports.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "bt/core/errors.hpp"
#include "control/guidance/yaw_controller.hpp"
#include "mission_test_support.hpp"

namespace talon::nodes::test {
namespace {

using bt::NodeStatus;

class FlyThroughTest : public MissionContextTest {
 protected:
  FlyThroughTest() {
    description_.p_BS = Eigen::Vector3d(1.75, 0.0, 0.0);
    UseSetup(MissionSetup{});
  }

  /// The command the last tick asked for.
  control::VelocityCommand Command() { return context().TakeCommand(); }

  /// kFlyThrough with its dash (overshoot_m 2.5, brake_m_s2 0) replaced by these ports.
  static std::string WithStop(const std::string& ports) {
    std::string xml = kFlyThrough;
    const std::string dash = "overshoot_m=\"2.5\" brake_m_s2=\"0\"";
    xml.replace(xml.find(dash), dash.size(), ports);
    return xml;
  }

  /// Loads `xml` with the tip 3 m short of a balloon at (15, 20, 3), ahead along x, and ticks
  /// once: full speed, sqrt(2 a d) being more there for every profile tried. The aim point.
  Eigen::Vector3d StartThreeMetresShort(const std::string& xml) {
    SetPose(Eigen::Vector3d(10.25, 20.0, 3.0), 0.0, 0.0);
    Frame({Seen(kBalloon_W, 1)});
    Load(xml);
    EXPECT_EQ(Tick(0.0), bt::NodeStatus::kRunning) << tree_->root().failure_reason();
    EXPECT_NEAR(Command().v_WB.x(), 2.5, 1e-9);
    return Belief(1).p_W + Eigen::Vector3d(0.0, 0.0, 0.1);
  }

  /// The body's position that puts the (level) tip along_m past aim_W along x.
  static Eigen::Vector3d BodyForTip(const Eigen::Vector3d& aim_W, double along_m) {
    return Eigen::Vector3d(aim_W.x() + along_m - 1.75, aim_W.y(), aim_W.z());
  }

  inline static const Eigen::Vector3d kBalloon_W{15.0, 20.0, 3.0};

  static constexpr const char* kFlyThrough =
      "<FlyThrough target=\"1\" speed_m_s=\"2.5\" aim_above_m=\"0.1\" commit_distance_m=\"1.0\" "
      "max_below_aim_m=\"0.2\" cross_track_gain_per_s=\"2.0\" height_gain_per_s=\"2.0\" "
      "max_descent_m_s=\"1.0\" pull_up_before_m=\"0.25\" "
      "climb_m_s=\"1.5\" climb_height_m=\"0.8\" overshoot_m=\"2.5\" brake_m_s2=\"0\" "
      "max_heading_error_deg=\"30\" course_settle_s=\"1.0\" min_course_speed_m_s=\"0.5\" "
      "min_inside_arena_m=\"1.0\" lost_timeout_s=\"0.5\" timeout_s=\"20\"/>";
};

TEST_F(FlyThroughTest, AimsTheTipAtTheRaisedCentreAtFullSpeedAndCountsAnAttempt) {
  // Body at x 10, tip at 11.75; balloon at 18: 2.5 m/s along x toward (18, 20, 3.1), the
  // 0.1 m of height closed at height_gain_per_s 2 (0.2 m/s), facing it already (no yaw rate).
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(18.0, 20.0, 3.0), 1)});
  Load(kFlyThrough);
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning) << tree_->root().failure_reason();
  EXPECT_EQ(Belief(1).attempts, 1);
  ASSERT_EQ(context().approaches().size(), 1u);
  EXPECT_EQ(context().current_target(), 1);
  EXPECT_TRUE(context().approaching());
  const Eigen::Vector3d aim_W = Belief(1).p_W + Eigen::Vector3d(0.0, 0.0, 0.1);
  const control::VelocityCommand command = Command();
  EXPECT_LT((command.v_WB - Eigen::Vector3d(2.5, 0.0, 2.0 * (aim_W.z() - 3.0))).norm(), 1e-9);
  EXPECT_NEAR(command.yaw_rate_rad_s, 0.0, 1e-9);
}

TEST_F(FlyThroughTest, HoldsTheHeightNoFasterThanMaxDescentDownOrClimbUp) {
  // 1.5 m above the balloon: the gain would ask 2 x 1.4 = 2.8 m/s down; max_descent_m_s is 1.
  SetPose(Eigen::Vector3d(10.0, 20.0, 4.5), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(18.0, 20.0, 3.0), 1)});
  Load(kFlyThrough);
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning) << tree_->root().failure_reason();
  control::VelocityCommand command = Command();
  EXPECT_NEAR(command.v_WB.z(), -1.0, 1e-12);
  EXPECT_NEAR(command.v_WB.head<2>().norm(), 2.5, 1e-9);
  // 1.5 m below it: 2 x 1.6 = 3.2 m/s up asked, climb_m_s 1.5 given.
  SetPose(Eigen::Vector3d(10.0, 20.0, 1.5), 0.0, 0.1);
  Frame({Seen(Eigen::Vector3d(18.0, 20.0, 3.0), 1)});
  EXPECT_EQ(Tick(0.1), NodeStatus::kRunning) << tree_->root().failure_reason();
  command = Command();
  EXPECT_NEAR(command.v_WB.z(), 1.5, 1e-12);
}

TEST_F(FlyThroughTest, HoldsTheHeightOfTheLevelTipNotOfThePitchedOne) {
  // Pitched 10 degrees nose up (braking), the tip 1.75 m ahead stands 1.75 sin(10 deg) =
  // 0.30 m above where it is with the body level. With the level tip at the aim point's
  // height, the hold asks for nothing; chasing the pitched tip it would sink at 0.6 m/s.
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(18.0, 20.0, 3.0), 1)});
  Load(kFlyThrough);
  ASSERT_EQ(Tick(0.0), NodeStatus::kRunning) << tree_->root().failure_reason();
  Command();
  const double aim_z_m = Belief(1).p_W.z() + 0.1;
  pose_ = LevelPose(Eigen::Vector3d(10.0, 20.0, aim_z_m), 0.0, 0.1);
  pose_.q_WB = pose_.q_WB * Eigen::Quaterniond(Eigen::AngleAxisd(-10.0 * std::numbers::pi / 180.0,
                                                                 Eigen::Vector3d::UnitY()));
  context().SetVehicle(pose_, PlatformHealth{});
  Frame({Seen(Eigen::Vector3d(18.0, 20.0, 3.0), 1)});
  ASSERT_EQ(Tick(0.1), NodeStatus::kRunning) << tree_->root().failure_reason();
  const Eigen::Vector3d p_WS_pitched = pose_.p_WB + pose_.q_WB * Eigen::Vector3d(1.75, 0.0, 0.0);
  ASSERT_NEAR(p_WS_pitched.z() - aim_z_m, 1.75 * std::sin(10.0 * std::numbers::pi / 180.0), 1e-9);
  ASSERT_NEAR(Belief(1).p_W.z() + 0.1, aim_z_m, 1e-9);  // seen alike from the pitched pose
  const control::VelocityCommand command = Command();
  EXPECT_NEAR(command.v_WB.z(), 0.0, 1e-9);
  EXPECT_NEAR(command.v_WB.head<2>().norm(), 2.5, 1e-9);
}

TEST_F(FlyThroughTest, TurnsTowardATargetOffItsNose) {
  // 20 deg left of the nose (counter-clockwise), inside the 30 deg gate: yaw rate positive.
  const double bearing_rad = 20.0 * std::numbers::pi / 180.0;
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(
      Eigen::Vector3d(10.0 + 8.0 * std::cos(bearing_rad), 20.0 + 8.0 * std::sin(bearing_rad), 3.0),
      1)});
  Load(kFlyThrough);
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning) << tree_->root().failure_reason();
  const double bearing_now_rad = std::atan2(Belief(1).p_W.y() - 20.0, Belief(1).p_W.x() - 10.0);
  EXPECT_NEAR(Command().yaw_rate_rad_s, control::YawController{}.Command(0.0, bearing_now_rad),
              1e-12);
  EXPECT_GT(bearing_now_rad, 0.0);
}

TEST_F(FlyThroughTest, FreezesTheLineClimbsOverThePoleAndSucceedsAfterTheOvershoot) {
  // tick t    tip from the aim point (along x)   FlyThrough
  //  1   0.0  -3.0 m                             RUNNING, tracking the belief
  //  2   0.1  -0.9 m                             frozen along +x
  //  3   0.2  -0.5 m, 0.1 m left, 0.1 m under    2.5 m/s along x; the offset closed at
  //           the belief moved 0.5 m aside        cross_track_gain_per_s 2 (v_y -0.2), the
  //                                              height at gain 2 (v_z +0.2), both from the
  //                                              frozen aim point
  //  4   0.3  -0.2 m, out of view                climbing at 1.5 m/s (within 0.25 m)
  //  5   0.8  +1.0 m, 0.5 m above the aim        RUNNING, still climbing (unseen 0.6 s, past
  //                                              lost_timeout_s: the frozen line needs no view)
  //  6   0.9  +2.4 m, 0.8 m above the aim        RUNNING, level: climbed climb_height_m
  //  7   1.0  +2.5 m                             SUCCESS: the overshoot is flown
  const Eigen::Vector3d p_WT(15.0, 20.0, 3.0);
  SetPose(Eigen::Vector3d(10.25, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(p_WT, 1)});
  Load(kFlyThrough);
  ASSERT_EQ(Tick(0.0), NodeStatus::kRunning) << tree_->root().failure_reason();
  Command();
  const Eigen::Vector3d aim_W = Belief(1).p_W + Eigen::Vector3d(0.0, 0.0, 0.1);
  const auto body_for_tip = [&](double along_m, double left_m, double above_m) {
    return Eigen::Vector3d(aim_W.x() + along_m - 1.75, aim_W.y() + left_m, aim_W.z() + above_m);
  };

  SetPose(body_for_tip(-0.9, 0.0, 0.0), 0.0, 0.1);
  Frame({Seen(p_WT, 1)});
  ASSERT_EQ(Tick(0.1), NodeStatus::kRunning) << tree_->root().failure_reason();
  control::VelocityCommand command = Command();
  EXPECT_LT((command.v_WB - Eigen::Vector3d(2.5, 0.0, 0.0)).norm(), 1e-9);
  EXPECT_NEAR(command.yaw_rate_rad_s, 0.0, 1e-12);

  SetPose(body_for_tip(-0.5, 0.1, -0.1), 0.0, 0.2);
  Frame({Seen(p_WT + Eigen::Vector3d(0.0, 0.5, 0.0), 1)});
  ASSERT_EQ(Tick(0.2), NodeStatus::kRunning) << tree_->root().failure_reason();
  ASSERT_GT(Belief(1).p_W.y(), aim_W.y() + 0.01);  // the belief moved; the line did not
  command = Command();
  EXPECT_LT((command.v_WB - Eigen::Vector3d(2.5, -0.2, 0.2)).norm(), 1e-9);

  SetPose(body_for_tip(-0.2, 0.0, 0.0), 0.0, 0.3);
  Frame({});
  ASSERT_EQ(Tick(0.3), NodeStatus::kRunning) << tree_->root().failure_reason();
  command = Command();
  EXPECT_LT((command.v_WB - Eigen::Vector3d(2.5, 0.0, 1.5)).norm(), 1e-9);

  SetPose(body_for_tip(1.0, 0.0, 0.5), 0.0, 0.8);
  ASSERT_EQ(Tick(0.8), NodeStatus::kRunning) << tree_->root().failure_reason();
  EXPECT_LT((Command().v_WB - Eigen::Vector3d(2.5, 0.0, 1.5)).norm(), 1e-9);

  SetPose(body_for_tip(2.4, 0.0, 0.8), 0.0, 0.9);
  ASSERT_EQ(Tick(0.9), NodeStatus::kRunning) << tree_->root().failure_reason();
  EXPECT_LT((Command().v_WB - Eigen::Vector3d(2.5, 0.0, 0.0)).norm(), 1e-9);

  SetPose(body_for_tip(2.5 + 1e-6, 0.0, 0.8), 0.0, 1.0);
  EXPECT_EQ(Tick(1.0), NodeStatus::kSuccess);
  EXPECT_EQ(Belief(1).attempts, 1);
}

TEST_F(FlyThroughTest, SlowsToAThroughSpeedAndBrakesToAStopTheOvershootPastTheAimPoint) {
  // brake_m_s2 2 to through_speed_m_s 1.1 by steady_before_m 1 short, then to a stop at
  // overshoot_m 0.3: the speed along the line is
  //   max(0.3, min(2.5, sqrt(1.1^2 + 4 max(0, -1 - along)), sqrt(4 max(0, 0.3 - along)))),
  // so the tip meets the balloon's near side (along -0.225) steady at 1.1 m/s.
  const Eigen::Vector3d aim_W = StartThreeMetresShort(
      WithStop("overshoot_m=\"0.3\" brake_m_s2=\"2.0\" through_speed_m_s=\"1.1\" "
               "steady_before_m=\"1.0\""));
  const struct {
    double along_m;
    double speed_m_s;
  } expected[] = {{-1.5, std::sqrt(1.21 + 4.0 * 0.5)},
                  {-0.9, 1.1},
                  {-0.225, 1.1},
                  {0.1, std::sqrt(4.0 * 0.2)},
                  {0.29, 0.3}};
  double t_s = 0.0;
  for (const auto& row : expected) {
    t_s += 0.1;
    SetPose(BodyForTip(aim_W, row.along_m), 0.0, t_s);
    Frame({Seen(kBalloon_W, 1)});
    ASSERT_EQ(Tick(t_s), NodeStatus::kRunning) << "along " << row.along_m;
    const control::VelocityCommand command = Command();
    EXPECT_NEAR(command.v_WB.x(), row.speed_m_s, 1e-9) << "along " << row.along_m;
    EXPECT_NEAR(command.v_WB.y(), 0.0, 1e-9) << "along " << row.along_m;
  }
  SetPose(BodyForTip(aim_W, 0.3 + 1e-6), 0.0, t_s + 0.1);
  EXPECT_EQ(Tick(t_s + 0.1), NodeStatus::kSuccess);
}

TEST_F(FlyThroughTest, TheThroughSpeedGivesWayToSpeedAndToTheStop) {
  // through_speed_m_s 3 above speed_m_s 2.5, overshoot_m 0, brake_m_s2 2: the steady stretch
  // is flown at no more than 2.5 m/s, and the stop at the aim point itself slows the tip to
  // sqrt(2 x 2 x 0.225) = 0.95 m/s at the balloon's near side; SUCCESS just past it.
  const Eigen::Vector3d aim_W = StartThreeMetresShort(
      WithStop("overshoot_m=\"0\" brake_m_s2=\"2.0\" through_speed_m_s=\"3.0\" "
               "steady_before_m=\"0\""));
  SetPose(BodyForTip(aim_W, -0.225), 0.0, 0.1);
  Frame({Seen(kBalloon_W, 1)});
  ASSERT_EQ(Tick(0.1), NodeStatus::kRunning) << tree_->root().failure_reason();
  EXPECT_NEAR(Command().v_WB.x(), std::sqrt(2.0 * 2.0 * 0.225), 1e-9);
  SetPose(BodyForTip(aim_W, 1e-6), 0.0, 0.2);
  EXPECT_EQ(Tick(0.2), NodeStatus::kSuccess);
}

TEST_F(FlyThroughTest, ByDefaultTheClimbStartsHalfAMetreShortOfTheAimPoint) {
  // Every port at its default: the tip held level on the balloon's centre (aim_above_m 0)
  // until it is pull_up_before_m (0.5 m) short of it, then climb_m_s (2 m/s), so that the
  // climb, at most 2 m/s2 on the default airframe, is under way by the skin (0.225 m short).
  const Eigen::Vector3d aim_W =
      StartThreeMetresShort("<FlyThrough target=\"1\"/>") - Eigen::Vector3d(0.0, 0.0, 0.1);
  SetPose(BodyForTip(aim_W, -0.55), 0.0, 0.1);
  Frame({Seen(kBalloon_W, 1)});
  ASSERT_EQ(Tick(0.1), NodeStatus::kRunning) << tree_->root().failure_reason();
  EXPECT_NEAR(Command().v_WB.z(), 0.0, 1e-9);
  SetPose(BodyForTip(aim_W, -0.45), 0.0, 0.2);
  Frame({Seen(kBalloon_W, 1)});
  ASSERT_EQ(Tick(0.2), NodeStatus::kRunning) << tree_->root().failure_reason();
  EXPECT_NEAR(Command().v_WB.z(), 2.0, 1e-9);
}

TEST_F(FlyThroughTest, AHeadingPastTheGateAbortsAndSaysBy) {
  // The balloon 40 deg right of the nose: past the 30 deg gate at once.
  const double bearing_rad = -40.0 * std::numbers::pi / 180.0;
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(
      Eigen::Vector3d(10.0 + 8.0 * std::cos(bearing_rad), 20.0 + 8.0 * std::sin(bearing_rad), 3.0),
      1)});
  Load(kFlyThrough);
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(),
            "heading 40 deg off the target's bearing, past max_heading_error_deg");
  EXPECT_EQ(Belief(1).attempts, 0);  // stopped by a gate before it began
  EXPECT_TRUE(context().approaches().empty());
}

TEST_F(FlyThroughTest, ACourseOffTheBearingAbortsOnlyOnceSettledAndAtSpeed) {
  // Facing the balloon 8 m ahead but moving 45 deg off: judged from course_settle_s (1 s) on,
  // and at min_course_speed_m_s (0.5) or more.
  const Eigen::Vector3d p_WT(18.0, 20.0, 3.0);
  const Eigen::Vector3d v_off_W(1.0, 1.0, 0.0);
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0, v_off_W);
  Frame({Seen(p_WT, 1)});
  Load(kFlyThrough);
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning) << tree_->root().failure_reason();
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 1.0, 0.3 * v_off_W.normalized());
  Frame({Seen(p_WT, 1)});
  EXPECT_EQ(Tick(1.0), NodeStatus::kRunning) << tree_->root().failure_reason();
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 1.1, v_off_W);
  Frame({Seen(p_WT, 1)});
  EXPECT_EQ(Tick(1.1), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(),
            "course 45 deg off the target's bearing, past max_heading_error_deg");
}

TEST_F(FlyThroughTest, ATargetBelievedByOrBeyondTheNetsAborts) {
  // The arena is x 0..100: a balloon at x 99.5 is 0.5 m inside, less than the 1 m asked; one
  // at 100.5 (a sighting the world model keeps, within 1 m of the nets) is outside.
  SetPose(Eigen::Vector3d(92.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(99.5, 20.0, 3.0), 1)});
  Load(kFlyThrough);
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(),
            "the target is believed 0.50 m inside the arena, less than min_inside_arena_m (1.00)");
  Frame({Seen(Eigen::Vector3d(100.5, 25.0, 3.0), 2)});
  Load("<FlyThrough target=\"2\"/>");
  EXPECT_EQ(Tick(0.1), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(), "the target is believed 0.50 m outside the arena");
}

TEST_F(FlyThroughTest, ADashThatCouldNotStopInsideTheGeofenceIsNotFlown) {
  // The fence is the arena less 1.5 m: x <= 98.5. A balloon at x 97 is 3 m inside the nets, but
  // the body ends the dash at 97 + 1.0 - 1.75 = 96.25 m at 2.5 m/s and cannot stop by 98.5.
  SetPose(Eigen::Vector3d(89.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(97.0, 20.0, 3.0), 1)});
  Load(kFlyThrough);
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(),
            "the dash's end could not stop inside the geofence: the target is too near the nets "
            "to fly through");
  // Flown across the arena toward the middle instead, it may.
  SetPose(Eigen::Vector3d(97.0, 12.0, 3.0), 0.5 * std::numbers::pi, 0.1);
  Frame({Seen(Eigen::Vector3d(97.0, 20.0, 3.0), 1)});
  Load(kFlyThrough);
  EXPECT_EQ(Tick(0.1), NodeStatus::kRunning) << tree_->root().failure_reason();
}

TEST_F(FlyThroughTest, ABrakedDashIsJudgedByWhereItStops) {
  // Braked, the body reaches the dash's end creeping (0.3 m/s), not at speed_m_s: the same
  // balloon at x 97 ends the body at 97 + 0.5 - 1.75 = 95.75 m, inside x <= 98.5; an overshoot
  // of 4 m would end it at 99.25 m, outside.
  const auto with_overshoot = [](const char* overshoot_m) {
    return WithStop(std::string("overshoot_m=\"") + overshoot_m + "\" brake_m_s2=\"1.5\"");
  };
  SetPose(Eigen::Vector3d(89.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(97.0, 20.0, 3.0), 1)});
  Load(with_overshoot("0.5"));
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning) << tree_->root().failure_reason();
  SetPose(Eigen::Vector3d(89.0, 20.0, 3.0), 0.0, 0.1);
  Frame({Seen(Eigen::Vector3d(97.0, 20.0, 3.0), 1)});
  Load(with_overshoot("4.0"));
  EXPECT_EQ(Tick(0.1), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(),
            "the dash's end could not stop inside the geofence: the target is too near the nets "
            "to fly through");
}

TEST_F(FlyThroughTest, ARefutedTargetAborts) {
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(18.0, 20.0, 3.0), 1)});
  context().world_model().Find(1)->refuted = true;
  Load(kFlyThrough);
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(),
            "the depth camera found the target further off than a balloon: clutter");
}

TEST_F(FlyThroughTest, TheCourseIsJudgedAlongTheTipsLineNotFromTheBody) {
  // Facing 28 deg left of a balloon 2.9 m ahead (inside the 30 deg gate), moving along the
  // line the node flies, from the tip (1.75 m ahead) to the balloon: 31 deg right of the
  // body's bearing, but on the tip's. Not an abort.
  const double yaw_rad = 28.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d p_WB(10.0, 20.0, 3.0);
  const Eigen::Vector3d p_WT(12.9, 20.0, 3.0);
  const Eigen::Vector3d p_WS =
      p_WB + 1.75 * Eigen::Vector3d(std::cos(yaw_rad), std::sin(yaw_rad), 0);
  const Eigen::Vector3d v_WB = 2.5 * (p_WT - p_WS).normalized();
  ASSERT_GT(std::abs(std::atan2(v_WB.y(), v_WB.x())) * 180.0 / std::numbers::pi, 30.0);
  SetPose(p_WB, yaw_rad, 0.0);
  Frame({Seen(p_WT, 1)});
  Load(kFlyThrough);
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning) << tree_->root().failure_reason();
  SetPose(p_WB, yaw_rad, 1.2, v_WB);
  Frame({Seen(p_WT, 1)});
  EXPECT_EQ(Tick(1.2), NodeStatus::kRunning) << tree_->root().failure_reason();
}

TEST_F(FlyThroughTest, ATipTooLowWhereTheLineIsFrozenAbortsOneTooHighFliesOn) {
  // 0.9 m short of the aim point (inside commit_distance_m 1, outside pull_up_before_m 0.25):
  // 0.3 m below it the spike would pass under the balloon into its pole; 0.3 m above it passes
  // over the top, a miss the look back tells, and the climb clears the pole.
  const Eigen::Vector3d p_WT(15.0, 20.0, 3.0);
  for (const double above_m : {-0.3, 0.3}) {
    SetPose(Eigen::Vector3d(10.0, 20.0, 3.1), 0.0, 0.0);
    Frame({Seen(p_WT, 1)});
    Load(kFlyThrough);
    ASSERT_EQ(Tick(0.0), NodeStatus::kRunning) << tree_->root().failure_reason();
    const Eigen::Vector3d aim_W = Belief(1).p_W + Eigen::Vector3d(0.0, 0.0, 0.1);
    SetPose(Eigen::Vector3d(aim_W.x() - 0.9 - 1.75, aim_W.y(), aim_W.z() + above_m), 0.0, 0.1);
    Frame({Seen(p_WT, 1)});
    if (above_m < 0.0) {
      EXPECT_EQ(Tick(0.1), NodeStatus::kFailure);
      EXPECT_EQ(tree_->root().failure_reason(),
                "the tip is 0.30 m below the aim point where the line is frozen, past "
                "max_below_aim_m");
    } else {
      EXPECT_EQ(Tick(0.1), NodeStatus::kRunning) << tree_->root().failure_reason();
    }
  }
}

TEST_F(FlyThroughTest, AHaltedAttackStartsAfreshWithTheLineUnfrozen) {
  // Frozen 0.9 m short along +x, halted, started again 5 m to the side facing the balloon: a
  // fresh attack flies straight at it at 2.5 m/s; the old frozen line would fly +x, with a
  // cross-track correction of 2 x 5 m/s.
  const Eigen::Vector3d p_WT(15.0, 20.0, 3.0);
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(p_WT, 1)});
  Load(kFlyThrough);
  ASSERT_EQ(Tick(0.0), NodeStatus::kRunning);
  SetPose(Eigen::Vector3d(p_WT.x() - 0.9 - 1.75, 20.0, 3.0), 0.0, 0.1);
  Frame({Seen(p_WT, 1)});
  ASSERT_EQ(Tick(0.1), NodeStatus::kRunning);
  Command();
  tree_->Halt();
  const Eigen::Vector3d p_WB(12.0, 25.0, 3.0);
  SetPose(p_WB, std::atan2(p_WT.y() - p_WB.y(), p_WT.x() - p_WB.x()), 0.2);
  Frame({Seen(p_WT, 1)});
  ASSERT_EQ(Tick(0.2), NodeStatus::kRunning) << tree_->root().failure_reason();
  const control::VelocityCommand command = Command();
  EXPECT_NEAR(command.v_WB.head<2>().norm(), 2.5, 1e-9);
  EXPECT_LT(command.v_WB.y(), -1.0);
  EXPECT_EQ(Belief(1).attempts, 2);
}

TEST_F(FlyThroughTest, ACommitDistanceOfZeroIsALoadError) {
  // The line would never be frozen: the tip would reach the aim point and turn back on it.
  EXPECT_THROW(Load("<FlyThrough target=\"1\" commit_distance_m=\"0\"/>"), bt::LoadError);
}

TEST_F(FlyThroughTest, LostBeforeTheLineIsFrozenFailsAfterTheTimeout) {
  const Eigen::Vector3d p_WT(18.0, 20.0, 3.0);
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(p_WT, 1)});
  Load(kFlyThrough);
  EXPECT_EQ(Tick(0.0), NodeStatus::kRunning);
  SetPose(Eigen::Vector3d(10.5, 20.0, 3.0), 0.0, 0.4);
  Frame({});
  EXPECT_EQ(Tick(0.4), NodeStatus::kRunning);  // 0.4 s unseen < lost_timeout_s 0.5
  EXPECT_GT(Command().v_WB.x(), 2.0);          // still flying at the belief
  SetPose(Eigen::Vector3d(10.75, 20.0, 3.0), 0.0, 0.5);
  EXPECT_EQ(Tick(0.5), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(), "lost the target with the tip 5.5 m from it");
}

TEST_F(FlyThroughTest, FailsAtOnceWithTheTargetOutOfViewAndAfterTheTimeout) {
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 0.0);
  Frame({Seen(Eigen::Vector3d(18.0, 20.0, 3.0), 1)});
  Frame({});
  Load(kFlyThrough);
  EXPECT_EQ(Tick(0.0), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(), "the target is not in view");
  EXPECT_EQ(Belief(1).attempts, 0);

  // Hovering in place, the target in view 8 m off: the attack gives up at timeout_s.
  Load("<FlyThrough target=\"1\" timeout_s=\"2\"/>");
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.0, 1.0);
  Frame({Seen(Eigen::Vector3d(18.0, 20.0, 3.0), 1)});
  EXPECT_EQ(Tick(1.0), NodeStatus::kRunning) << tree_->root().failure_reason();
  Frame({Seen(Eigen::Vector3d(18.0, 20.0, 3.0), 1)});
  EXPECT_EQ(Tick(2.9), NodeStatus::kRunning);
  Frame({Seen(Eigen::Vector3d(18.0, 20.0, 3.0), 1)});
  EXPECT_EQ(Tick(3.0), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(), "the attack took longer than timeout_s");
}

}  // namespace
}  // namespace talon::nodes::test
