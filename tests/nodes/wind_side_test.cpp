// The leaves that mind which side of a balloon the vehicle comes from once the wind is known:
// ChangeCourse heads for the downwind side, ApproachWhileInFrame gives up rather than close
// in from upwind. The wind comes from the context's TiltWindEstimate, fed a vehicle that
// stood level and then hovered leaning into a wind blowing toward +y.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "fake_team_link.hpp"
#include "mission_test_support.hpp"
#include "nodes/team/team_member.hpp"

namespace talon::nodes::test {
namespace {

using bt::NodeStatus;

constexpr double kDeg = std::numbers::pi / 180.0;

class InWind : public MissionContextTest {
 protected:
  /// lean_deg 1.6: a tilt of sin(1.6 deg) = 0.028 is the M600's drag (the estimate's prior
  /// curve, (0.0032 + 0.00164 w) w) in a 3.3 m/s wind; 6.5 deg tells 7.3 m/s, a strong one.
  /// stand_first: the vehicle stands on the ground for a second, so the lean error is
  /// measured; without, it takes off at once, and the lean error blurs a light wind's
  /// direction.
  explicit InWind(double lean_deg = 1.6, bool stand_first = true) {
    pose_ = LevelPose(Eigen::Vector3d(20.0, 20.0, 0.3), 0.0, 0.0);
    UseSetup(MissionSetup{});
    double t = 0.0;
    for (; t < (stand_first ? 1.0 : 0.01); t += 0.02)
      SetPose(Eigen::Vector3d(20.0, 20.0, 0.3), 0.0, t);
    // Hovering at 4 m leaning toward -y (a turn about +x tips z toward -y): the wind blows
    // toward +y. For 29 s: along the body's y axis, the wind's direction is told slowly (a
    // wind a little off it drags along x only by the rotors' linear slope).
    for (; t < 30.0; t += 0.02) {
      pose_ = LevelPose(Eigen::Vector3d(20.0, 20.0, 4.0), 0.0, t);
      pose_.q_WB = Eigen::AngleAxisd(lean_deg * kDeg, Eigen::Vector3d::UnitX()) * pose_.q_WB;
      context_->SetVehicle(pose_, PlatformHealth{});
    }
    now_s_ = t;
  }

  /// From p_WB, facing the balloon at p_WT and seeing it: the direction ChangeCourse flies.
  Eigen::Vector2d HeadingFrom(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& p_WT,
                              const std::string& extra_ports = "") {
    const Eigen::Vector3d to_target = p_WT - p_WB;
    SetPose(p_WB, std::atan2(to_target.y(), to_target.x()), now_s_);
    Frame({Seen(p_WT, 1)});
    Load("<ChangeCourse target=\"1\" range_m=\"8.0\"" + extra_ports + "/>");
    EXPECT_EQ(Tick(now_s_), NodeStatus::kRunning);
    return context().TakeCommand().v_WB.head<2>().normalized();
  }

  /// From p_WB, facing the balloon at p_WT and seeing it: ApproachWhileInFrame's first tick.
  NodeStatus ApproachTick(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& p_WT,
                          const std::string& extra_ports) {
    const Eigen::Vector3d to_target = p_WT - p_WB;
    SetPose(p_WB, std::atan2(to_target.y(), to_target.x()), now_s_);
    Frame({Seen(p_WT, 1)});
    Load("<ApproachWhileInFrame target=\"1\"" + extra_ports + "/>");
    return Tick(now_s_);
  }

  /// From 3 m off the balloon at `off_deg` from downwind, facing and seeing it: what
  /// ApproachWhileInFrame does on its first tick.
  NodeStatus ApproachFrom(double off_deg, const std::string& extra_ports = "") {
    const Eigen::Vector3d p_WT(30.0, 20.0, 4.0);
    const Eigen::Vector2d from_target(-std::sin(off_deg * kDeg), std::cos(off_deg * kDeg));
    const Eigen::Vector3d p_WB(p_WT.x() + 3.0 * from_target.x(), p_WT.y() + 3.0 * from_target.y(),
                               4.0);
    return ApproachTick(p_WB, p_WT, extra_ports);
  }

  static double DegreesBetween(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) / kDeg;
  }

  double now_s_ = 0.0;
};

TEST_F(InWind, TheWindIsKnownFromTheHover) {
  const auto downwind = context().downwind_W();
  ASSERT_TRUE(downwind.has_value());
  EXPECT_LT(DegreesBetween(*downwind, Eigen::Vector2d::UnitY()), 1.0);
}

TEST_F(InWind,
       ChangeCourseABalloonAcrossTheWindIsApproachedFromTheDownwindSideTurnedTowardTheVehicle) {
  // The vehicle 10 m west of the balloon, 90 degrees off downwind (+y), outside the 75
  // degrees that count as downwind. It aims for the stand-off point 5.6 m from the balloon,
  // its direction downwind turned 70 degrees toward the vehicle: (-sin 70, cos 70), not the
  // point straight downwind (a longer way round).
  const Eigen::Vector3d p_WT(30.0, 20.0, 4.0);
  const Eigen::Vector2d aim_W =
      p_WT.head<2>() + 5.6 * Eigen::Vector2d(-std::sin(70 * kDeg), std::cos(70 * kDeg));
  const Eigen::Vector2d heading = HeadingFrom(Eigen::Vector3d(20.0, 20.0, 4.0), p_WT);
  EXPECT_LT(DegreesBetween(heading, aim_W - Eigen::Vector2d(20.0, 20.0)), 1.0);
}

TEST_F(InWind, ChangeCourseTheConeAndStandOffArePorts) {
  // As above, with the aim turned 30 degrees (not 70) and the stand-off at half of range_m
  // (4 m, not 5.6): the aim point is (-sin 30, cos 30) * 4 m from the balloon.
  const Eigen::Vector3d p_WT(30.0, 20.0, 4.0);
  const Eigen::Vector2d aim_W =
      p_WT.head<2>() + 4.0 * Eigen::Vector2d(-std::sin(30 * kDeg), std::cos(30 * kDeg));
  const Eigen::Vector2d heading =
      HeadingFrom(Eigen::Vector3d(20.0, 20.0, 4.0), p_WT,
                  " moderate_aim_turn_deg=\"30\" standoff_fraction=\"0.5\"");
  EXPECT_LT(DegreesBetween(heading, aim_W - Eigen::Vector2d(20.0, 20.0)), 1.0);
}

TEST_F(InWind, ChangeCourseABalloonAlreadyFromTheDownwindSideIsFlownStraightAt) {
  // The vehicle 12 m from the balloon, 60 degrees off downwind: inside the 70 degrees the aim
  // may turn, so it lies on the line between them and the course is straight at the balloon.
  const Eigen::Vector3d p_WT(30.0, 20.0, 4.0);
  const Eigen::Vector2d from_target(-std::sin(60 * kDeg), std::cos(60 * kDeg));
  const Eigen::Vector3d p_WB(p_WT.x() + 12.0 * from_target.x(), p_WT.y() + 12.0 * from_target.y(),
                             4.0);
  const Eigen::Vector2d heading = HeadingFrom(p_WB, p_WT);
  EXPECT_LT(DegreesBetween(heading, -from_target), 1.0);
}

TEST_F(InWind, ChangeCourseWithTheRadioGoneStandsInsideItsOwnCell) {
  // Seed 3 of team_radio_gone: a UAV stood downwind of a balloon by the edge of its cell, 4 m
  // into its neighbour's, where the neighbour swept unseen, and they collided. Here the cell
  // ends 1 m north of the balloon and the wind blows north: the downwind stand (70 degrees
  // turned toward the vehicle, y 21.9) is past the edge; one step round toward the vehicle,
  // 15 + 70 degrees off downwind, is the first inside.
  FakeTeamLink link;
  TeamMember member(0, link, {}, {control::ConvexPolygon::Box({5, 5}, {95, 21}), {}, {}});
  context().set_team(&member);  // never heard from the manager: silent since 5 s
  const Eigen::Vector3d p_WB(20.0, 20.0, 4.0);
  const Eigen::Vector3d p_WT(30.0, 20.0, 4.0);
  const Eigen::Vector2d stand_W =
      p_WT.head<2>() + 5.6 * Eigen::Vector2d(-std::sin(85 * kDeg), std::cos(85 * kDeg));
  EXPECT_LT(DegreesBetween(HeadingFrom(p_WB, p_WT), stand_W - p_WB.head<2>()), 1.0);
  const Eigen::Vector2d downwind_stand_W =
      p_WT.head<2>() + 5.6 * Eigen::Vector2d(-std::sin(70 * kDeg), std::cos(70 * kDeg));
  EXPECT_LT(DegreesBetween(HeadingFrom(p_WB, p_WT, " alone_in_own_cell=\"false\""),
                           downwind_stand_W - p_WB.head<2>()),
            1.0);
  context().set_team(nullptr);
}

class InStrongWind : public InWind {
 protected:
  InStrongWind() : InWind(6.5) {}
};

TEST_F(InStrongWind, ChangeCourseTheSideNarrowsTo45DegreesAimedStraightDownwind) {
  ASSERT_GT(context().wind().wind_W_m_s().norm(), 6.0);
  // As across the wind above, but the aim is the point straight downwind of the balloon.
  const Eigen::Vector3d p_WT(30.0, 20.0, 4.0);
  const Eigen::Vector2d aim_W = p_WT.head<2>() + 5.6 * Eigen::Vector2d::UnitY();
  const Eigen::Vector2d heading = HeadingFrom(Eigen::Vector3d(20.0, 20.0, 4.0), p_WT);
  EXPECT_LT(DegreesBetween(heading, aim_W - Eigen::Vector2d(20.0, 20.0)), 1.0);
  // 60 degrees off downwind, straight in in a moderate wind, is not on the side here: the
  // course bends away from the straight line to the balloon.
  const Eigen::Vector2d from_target(-std::sin(60 * kDeg), std::cos(60 * kDeg));
  const Eigen::Vector3d p_WB(p_WT.x() + 12.0 * from_target.x(), p_WT.y() + 12.0 * from_target.y(),
                             4.0);
  EXPECT_GT(DegreesBetween(HeadingFrom(p_WB, p_WT), -from_target), 5.0);
}

TEST_F(InStrongWind, ChangeCourseByTheDownwindNetStandsAsFarDownwindAsTheFenceLeaves) {
  // The balloon 3.5 m inside the north net's fence line (y 38.5), the wind toward the net: the
  // stand straight downwind (5.6 m north) is outside. Stepping 15 degrees round from downwind
  // toward the vehicle (west), the first stand 1 m inside the fence, y <= 37.5, is 75 degrees
  // round (35 + 5.6 cos 60 = 37.8 is not; 35 + 5.6 cos 75 = 36.4 is). Strong wind: no aim turn.
  const Eigen::Vector3d p_WT(30.0, 35.0, 4.0);
  const Eigen::Vector3d p_WB(20.0, 35.0, 4.0);
  const auto stand_at = [&](double off_deg) {
    return Eigen::Vector2d(p_WT.head<2>() + 5.6 * Eigen::Vector2d(-std::sin(off_deg * kDeg),
                                                                  std::cos(off_deg * kDeg)));
  };
  EXPECT_LT(DegreesBetween(HeadingFrom(p_WB, p_WT), stand_at(75.0) - p_WB.head<2>()), 1.0);
  // In steps of 90 degrees the only sides are downwind and across: the stand is straight west.
  EXPECT_LT(DegreesBetween(HeadingFrom(p_WB, p_WT, " side_step_deg=\"90\""),
                           stand_at(90.0) - p_WB.head<2>()),
            1.0);
}

TEST_F(InWind, ChangeCourseWithFromDownwindOffTheCourseIsStraightEvenAcrossTheWind) {
  const Eigen::Vector3d p_WT(30.0, 20.0, 4.0);
  SetPose(Eigen::Vector3d(20.0, 20.0, 4.0), 0.0, now_s_);
  Frame({Seen(p_WT, 1)});
  Load("<ChangeCourse target=\"1\" range_m=\"8.0\" from_downwind=\"false\"/>");
  EXPECT_EQ(Tick(now_s_), NodeStatus::kRunning);
  EXPECT_LT(DegreesBetween(context().TakeCommand().v_WB.head<2>(), Eigen::Vector2d::UnitX()), 1.0);
}

TEST_F(InStrongWind, ApproachClosesInFromTheDownwindSideAndGivesUpFromUpwind) {
  EXPECT_EQ(ApproachFrom(60.0), NodeStatus::kRunning);
  EXPECT_EQ(ApproachFrom(120.0), NodeStatus::kFailure);
  EXPECT_EQ(tree_->root().failure_reason(),
            "came round upwind of the target, where its freed pole would spring");
  // The ports widen it, or raise the wind it takes.
  EXPECT_EQ(ApproachFrom(120.0, " max_off_downwind_deg=\"130\""), NodeStatus::kRunning);
  EXPECT_EQ(ApproachFrom(120.0, " strong_wind_m_s=\"10\""), NodeStatus::kRunning);
  // 3 m off is outside a 2 m check range: not checked yet.
  EXPECT_EQ(ApproachFrom(120.0, " upwind_check_range_m=\"2\""), NodeStatus::kRunning);
}

TEST_F(InStrongWind, ChangeCourseTheWindThatCountsAsStrongIsAPort) {
  // With the strong cone only from 20 m/s, the 7.3 m/s wind is moderate: the aim turns 70
  // degrees toward the vehicle again, as in InWind.
  const Eigen::Vector3d p_WT(30.0, 20.0, 4.0);
  const Eigen::Vector2d aim_W =
      p_WT.head<2>() + 5.6 * Eigen::Vector2d(-std::sin(70 * kDeg), std::cos(70 * kDeg));
  const Eigen::Vector2d heading = HeadingFrom(Eigen::Vector3d(20.0, 20.0, 4.0), p_WT,
                                              " moderate_wind_m_s=\"19\" strong_wind_m_s=\"20\"");
  EXPECT_LT(DegreesBetween(heading, aim_W - Eigen::Vector2d(20.0, 20.0)), 1.0);
}

class InLightWind : public InWind {
 protected:
  // sin(1 deg) on the prior's curve: a 2.4 m/s wind.
  InLightWind() : InWind(1.0) {}
};

TEST_F(InLightWind, ApproachClosesInFromAnySideBelowTheStrongWind) {
  // Under strong_wind_m_s (3.0) the guard would only cost retries (by the nets, endless ones).
  ASSERT_LT(DegreesBetween(context().wind().wind_W_m_s(), Eigen::Vector2d::UnitY()), 5.0);
  EXPECT_LT(context().wind().wind_W_m_s().norm(), 3.0);
  EXPECT_EQ(ApproachFrom(120.0), NodeStatus::kRunning);
}

TEST_F(InWind, ApproachGivesUpFromUpwindFromTheDefaultStrongWind) {
  // 3.3 m/s estimated is over the default strong_wind_m_s (3): a wind whose freed pole
  // springs far.
  EXPECT_EQ(ApproachFrom(120.0), NodeStatus::kFailure);
  EXPECT_EQ(ApproachFrom(120.0, " strong_wind_m_s=\"4.5\""), NodeStatus::kRunning);
}

TEST_F(InWind, FlyThroughIsNotStartedInAWindAtMaxWindOrMore) {
  // The 3.3 m/s wind of the hover: at the default max_wind_m_s (2) the attack is not started
  // and counts no attempt; with the gate at 5 m/s, or off (0), it flies.
  const double wind_m_s = context().wind().wind_W_m_s().norm();
  ASSERT_GT(wind_m_s, 2.5);
  ASSERT_LT(wind_m_s, 5.0);
  const Eigen::Vector3d p_WT(30.0, 20.0, 4.0);
  SetPose(Eigen::Vector3d(22.0, 20.0, 4.0), 0.0, now_s_);
  Frame({Seen(p_WT, 1)});
  Load("<FlyThrough target=\"1\"/>");
  EXPECT_EQ(Tick(now_s_), NodeStatus::kFailure);
  char reason[96];
  std::snprintf(reason, sizeof reason, "the estimated wind, %.1f m/s, is at max_wind_m_s or more",
                wind_m_s);
  EXPECT_EQ(tree_->root().failure_reason(), reason);
  EXPECT_EQ(Belief(1).attempts, 0);
  for (const char* gate : {"5", "0"}) {
    Load(std::string("<FlyThrough target=\"1\" max_wind_m_s=\"") + gate + "\"/>");
    Frame({Seen(p_WT, 1)});
    EXPECT_EQ(Tick(now_s_), NodeStatus::kRunning) << gate << ": " << tree_->root().failure_reason();
  }
  EXPECT_EQ(Belief(1).attempts, 2);
}

class InUntoldWind : public InWind {
 protected:
  // sin(0.6 deg) on the prior's curve: a 1.7 m/s wind, its direction uncertain by more than
  // 0.35 rad with the lean error unmeasured: not told.
  InUntoldWind() : InWind(0.6, false) {}
};

TEST_F(InUntoldWind, ChangeCourseTakesTheBestEstimateForTheWindFromUntoldWindSpeed) {
  ASSERT_FALSE(context().downwind_W().has_value());
  const double wind_m_s = context().wind().wind_W_m_s().norm();
  ASSERT_GT(wind_m_s, 1.0);
  // As across a told wind: the stand-off point 5.6 m from the balloon, downwind (+y) turned
  // 70 degrees toward the vehicle.
  const Eigen::Vector3d p_WT(30.0, 20.0, 4.0);
  const Eigen::Vector2d downwind_W = context().wind().wind_W_m_s().normalized();
  ASSERT_LT(DegreesBetween(downwind_W, Eigen::Vector2d::UnitY()), 10.0);
  const Eigen::Vector2d aim_W = p_WT.head<2>() + 5.6 * (Eigen::Rotation2Dd(70 * kDeg) * downwind_W);
  const Eigen::Vector2d heading = HeadingFrom(Eigen::Vector3d(20.0, 20.0, 4.0), p_WT);
  EXPECT_LT(DegreesBetween(heading, aim_W - Eigen::Vector2d(20.0, 20.0)), 1.0);
  // Above the estimate, or off: straight at the balloon.
  const std::string above = " untold_wind_m_s=\"" + std::to_string(wind_m_s + 0.1) + "\"";
  EXPECT_LT(DegreesBetween(HeadingFrom(Eigen::Vector3d(20.0, 20.0, 4.0), p_WT, above),
                           Eigen::Vector2d::UnitX()),
            1.0);
  EXPECT_LT(
      DegreesBetween(HeadingFrom(Eigen::Vector3d(20.0, 20.0, 4.0), p_WT, " untold_wind_m_s=\"0\""),
                     Eigen::Vector2d::UnitX()),
      1.0);
}

}  // namespace
}  // namespace talon::nodes::test
