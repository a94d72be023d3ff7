#include "control/safety/pole_clearance.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace talon::control {
namespace {

// Default parameters: clearance 1.5 m, overfly margin 0.8 m, look-ahead 1.5 s, escape
// 0.5 m/s. The vehicle stands at the origin, 2 m up; poles are 2.5 m tall.
constexpr double kPoleTop_m = 2.5;

UavState At(const Eigen::Vector3d& p_WB) {
  UavState state;
  state.p_WB = p_WB;
  return state;
}

VelocityCommand Velocity(double vx, double vy, double vz = 0.0, double yaw_rate = 0.0) {
  VelocityCommand command;
  command.v_WB = Eigen::Vector3d(vx, vy, vz);
  command.yaw_rate_rad_s = yaw_rate;
  return command;
}

TEST(PoleClearance, HeadOnCommandLosesItsTowardPartAndStepsSideways) {
  // Given a pole 3 m ahead and a command of 2 m/s straight at it (reaching it within the
  // look-ahead), then the toward part is removed and a 0.5 m/s step to the left is added
  // (exactly head on it steps left). Nothing of the command's way forward is left, so it
  // climbs at climb_speed_m_s to go over the pole; the yaw rate passes through.
  const PoleClearance filter(PoleClearance::Params{});
  const std::vector<PoleObstacle> poles{{Eigen::Vector2d(3.0, 0.0), kPoleTop_m}};
  const PoleClearance::Result result =
      filter.Filter(At({0.0, 0.0, 2.0}), Velocity(2.0, 0.0, 0.3, 0.1), poles);
  EXPECT_TRUE(result.acted);
  EXPECT_NEAR(result.command.v_WB.x(), 0.0, 1e-12);
  EXPECT_NEAR(result.command.v_WB.y(), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(result.command.v_WB.z(), PoleClearance::Params{}.climb_speed_m_s);
  EXPECT_DOUBLE_EQ(result.command.yaw_rate_rad_s, 0.1);
}

TEST(PoleClearance, APairOfPolesBlockingTheWayMakesItClimbOverThem) {
  // Two poles 2.8 m apart, 2 m ahead either side of the track: a gap narrower than twice
  // the clearance. Their toward parts cancel the command's way forward, so it climbs.
  const PoleClearance filter(PoleClearance::Params{});
  const std::vector<PoleObstacle> poles{{Eigen::Vector2d(2.0, 1.4), kPoleTop_m},
                                        {Eigen::Vector2d(2.0, -1.4), kPoleTop_m}};
  const PoleClearance::Result result =
      filter.Filter(At({0.0, 0.0, 2.0}), Velocity(2.0, 0.0, 0.0, 0.0), poles);
  EXPECT_TRUE(result.acted);
  EXPECT_LT(result.command.v_WB.x(), 1.0);
  EXPECT_DOUBLE_EQ(result.command.v_WB.z(), PoleClearance::Params{}.climb_speed_m_s);
}

TEST(PoleClearance, HeadOnStepGoesToTheSideTheCommandLeansTo) {
  // A command leaning slightly right (-y) keeps its sideways part and steps further right:
  // v = (0, -0.1) - 0.5 * (0, 1).
  const PoleClearance filter(PoleClearance::Params{});
  const std::vector<PoleObstacle> poles{{Eigen::Vector2d(3.0, 0.0), kPoleTop_m}};
  const PoleClearance::Result result =
      filter.Filter(At({0.0, 0.0, 2.0}), Velocity(2.0, -0.1), poles);
  EXPECT_TRUE(result.acted);
  EXPECT_NEAR(result.command.v_WB.x(), 0.0, 1e-12);
  EXPECT_NEAR(result.command.v_WB.y(), -0.6, 1e-12);
}

TEST(PoleClearance, GlancingCommandKeepsOnlyItsTangentialPart) {
  // Pole at 45 degrees, 2 m away; command (1, 1) * 1.0 plus a sideways (1, -1) * 0.5:
  // the toward part (along (1, 1)/sqrt 2) is removed, the tangential part (0.5, -0.5) stays
  // and is above 0.3 m/s, so no step is added.
  const PoleClearance filter(PoleClearance::Params{});
  const std::vector<PoleObstacle> poles{{Eigen::Vector2d(2.0, 2.0) / std::sqrt(2.0), kPoleTop_m}};
  const PoleClearance::Result result =
      filter.Filter(At({0.0, 0.0, 2.0}), Velocity(1.5, 0.5), poles);
  EXPECT_TRUE(result.acted);
  EXPECT_NEAR(result.command.v_WB.x(), 0.5, 1e-12);
  EXPECT_NEAR(result.command.v_WB.y(), -0.5, 1e-12);
}

TEST(PoleClearance, PassingBeyondTheClearanceIsUnchanged) {
  // Flying along x past a pole 2 m to the side (more than 1.5 m): closest approach 2 m.
  const PoleClearance filter(PoleClearance::Params{});
  const std::vector<PoleObstacle> poles{{Eigen::Vector2d(3.0, 2.0), kPoleTop_m}};
  const VelocityCommand command = Velocity(2.0, 0.0, 0.2);
  const PoleClearance::Result result = filter.Filter(At({0.0, 0.0, 2.0}), command, poles);
  EXPECT_FALSE(result.acted);
  EXPECT_EQ(result.command.v_WB, command.v_WB);
}

TEST(PoleClearance, PassingJustInsideTheClearanceActs) {
  // The same pass 1.4 m to the side is inside the clearance: the counterpart of the above.
  const PoleClearance filter(PoleClearance::Params{});
  const std::vector<PoleObstacle> poles{{Eigen::Vector2d(3.0, 1.4), kPoleTop_m}};
  const PoleClearance::Result result =
      filter.Filter(At({0.0, 0.0, 2.0}), Velocity(2.0, 0.0), poles);
  EXPECT_TRUE(result.acted);
}

TEST(PoleClearance, APolesExtraClearanceWidensItsBerthAlone) {
  // The pass 2 m to the side clears 1.5 m, but not 1.5 m plus a pole's own 0.6 m; a second
  // pole without extra clearance, 2 m to the other side, still counts only the 1.5 m.
  const PoleClearance filter(PoleClearance::Params{});
  const std::vector<PoleObstacle> wide{{Eigen::Vector2d(3.0, 2.0), kPoleTop_m, 0.6}};
  EXPECT_TRUE(filter.Filter(At({0.0, 0.0, 2.0}), Velocity(2.0, 0.0), wide).acted);
  const std::vector<PoleObstacle> narrow{{Eigen::Vector2d(3.0, -2.0), kPoleTop_m, 0.0}};
  EXPECT_FALSE(filter.Filter(At({0.0, 0.0, 2.0}), Velocity(2.0, 0.0), narrow).acted);
}

TEST(PoleClearance, AboveThePoleTopPlusMarginIsUnchanged) {
  // Head on, but above top + margin: the pole does not count. Just below it does.
  const PoleClearance filter(PoleClearance::Params{});
  const double over_m = kPoleTop_m + PoleClearance::Params{}.overfly_margin_m;
  const std::vector<PoleObstacle> poles{{Eigen::Vector2d(3.0, 0.0), kPoleTop_m}};
  const VelocityCommand command = Velocity(2.0, 0.0);
  const PoleClearance::Result above = filter.Filter(At({0.0, 0.0, over_m + 0.01}), command, poles);
  EXPECT_FALSE(above.acted);
  EXPECT_EQ(above.command.v_WB, command.v_WB);
  const PoleClearance::Result below = filter.Filter(At({0.0, 0.0, over_m - 0.01}), command, poles);
  EXPECT_TRUE(below.acted);
}

TEST(PoleClearance, OverAPoleWithinTheClearanceItDoesNotSink) {
  // Passing over the pole, 1 m from it horizontally, a command to descend keeps its
  // horizontal part and loses its descent; once past the clearance it may descend again.
  const PoleClearance filter(PoleClearance::Params{});
  const double over_m = kPoleTop_m + PoleClearance::Params{}.overfly_margin_m + 0.1;
  const std::vector<PoleObstacle> poles{{Eigen::Vector2d(1.0, 0.0), kPoleTop_m}};
  const PoleClearance::Result over =
      filter.Filter(At({0.0, 0.0, over_m}), Velocity(2.0, 0.0, -0.5, 0.0), poles);
  EXPECT_TRUE(over.acted);
  EXPECT_DOUBLE_EQ(over.command.v_WB.x(), 2.0);
  EXPECT_DOUBLE_EQ(over.command.v_WB.z(), 0.0);
  const PoleClearance::Result past =
      filter.Filter(At({3.5, 0.0, over_m}), Velocity(2.0, 0.0, -0.5, 0.0), poles);
  EXPECT_FALSE(past.acted);
  EXPECT_DOUBLE_EQ(past.command.v_WB.z(), -0.5);
}

TEST(PoleClearance, HighOverAPoleItMaySinkDownToTheMarginButNotPast) {
  // 1 m above top + margin + 0.1 m, over the pole: in the 1.5 s look-ahead it may sink that
  // 1 m (0.67 m/s), no faster; a slower descent is left as it is.
  const PoleClearance::Params params;
  const PoleClearance filter(params);
  const double high_m = kPoleTop_m + params.overfly_margin_m + 0.1 + 1.0;
  const std::vector<PoleObstacle> poles{{Eigen::Vector2d(1.0, 0.0), kPoleTop_m}};
  const PoleClearance::Result slow =
      filter.Filter(At({0.0, 0.0, high_m}), Velocity(1.0, 0.0, -0.5), poles);
  EXPECT_FALSE(slow.acted);
  EXPECT_DOUBLE_EQ(slow.command.v_WB.z(), -0.5);
  const PoleClearance::Result fast =
      filter.Filter(At({0.0, 0.0, high_m}), Velocity(1.0, 0.0, -2.0), poles);
  EXPECT_TRUE(fast.acted);
  EXPECT_NEAR(fast.command.v_WB.z(), -1.0 / params.lookahead_s, 1e-12);
  EXPECT_DOUBLE_EQ(fast.command.v_WB.x(), 1.0);
}

TEST(PoleClearance, InsideTheClearancePushesStraightOut) {
  // 1 m from a pole at +x with no command: pushed out at the escape speed, -0.5 m/s along x.
  const PoleClearance filter(PoleClearance::Params{});
  const std::vector<PoleObstacle> poles{{Eigen::Vector2d(1.0, 0.0), kPoleTop_m}};
  const PoleClearance::Result still = filter.Filter(At({0.0, 0.0, 2.0}), Velocity(0.0, 0.0), poles);
  EXPECT_TRUE(still.acted);
  EXPECT_NEAR(still.command.v_WB.x(), -0.5, 1e-12);
  EXPECT_NEAR(still.command.v_WB.y(), 0.0, 1e-12);
  // Moving along the pole's tangent (+y) keeps that and adds the push out.
  const PoleClearance::Result sliding =
      filter.Filter(At({0.0, 0.0, 2.0}), Velocity(0.0, 1.0), poles);
  EXPECT_NEAR(sliding.command.v_WB.x(), -0.5, 1e-12);
  EXPECT_NEAR(sliding.command.v_WB.y(), 1.0, 1e-12);
}

TEST(PoleClearance, NoPolesLeavesTheCommand) {
  const PoleClearance filter(PoleClearance::Params{});
  const VelocityCommand command = Velocity(1.0, 2.0, 3.0, 0.4);
  const PoleClearance::Result result = filter.Filter(At({0.0, 0.0, 2.0}), command, {});
  EXPECT_FALSE(result.acted);
  EXPECT_EQ(result.command.v_WB, command.v_WB);
  EXPECT_EQ(result.command.yaw_rate_rad_s, command.yaw_rate_rad_s);
}

TEST(PoleClearance, RejectsNonPositiveParameters) {
  PoleClearance::Params params;
  params.clearance_m = 0.0;
  EXPECT_THROW(PoleClearance{params}, std::invalid_argument);
  params = {};
  params.overfly_margin_m = -0.1;
  EXPECT_THROW(PoleClearance{params}, std::invalid_argument);
  params = {};
  params.lookahead_s = 0.0;
  EXPECT_THROW(PoleClearance{params}, std::invalid_argument);
  params = {};
  params.escape_speed_m_s = 0.0;
  EXPECT_THROW(PoleClearance{params}, std::invalid_argument);
}

}  // namespace
}  // namespace talon::control
