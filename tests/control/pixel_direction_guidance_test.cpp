#include "control/guidance/pixel_direction_guidance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "control/frames/attitude.hpp"
#include "control/frames/gimbal_angles.hpp"

namespace talon::control {
namespace {

constexpr double kPi = std::numbers::pi;

PixelDirectionGuidance::Params TestParams() {
  PixelDirectionGuidance::Params p;
  p.focal_length_px = 320.0;
  p.principal_point_px = {320.0, 240.0};
  p.cruise_speed_m_s = 2.0;
  p.terminal_speed_m_s = 1.0;
  p.slow_down_range_m = 6.0;
  p.terminal_range_m = 2.0;
  p.lead_time_max_s = 0.0;
  p.yaw = YawController{1.0, 0.5};
  return p;
}

UavState LevelAt(double yaw_rad) {
  UavState state;
  state.R_WB = Attitude{0, 0, yaw_rad}.R_WB();
  return state;
}

TEST(PixelDirectionGuidance, CentredPixelFliesStraightAhead) {
  // given a level vehicle heading north-east, camera forward, balloon at the image centre
  const PixelDirectionGuidance guidance(TestParams());
  PixelDirectionGuidance::Observation seen;
  seen.pixel_px = {320, 240};
  // when
  const auto out = guidance.Compute(LevelAt(kPi / 4), GimbalAngles{}.R_BC(), seen);
  // then it flies north-east at cruise speed and does not turn
  const double c = std::sqrt(2.0);
  EXPECT_NEAR((out.command.v_WB - Eigen::Vector3d(c, c, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(out.command.yaw_rate_rad_s, 0.0, 1e-12);
  EXPECT_NEAR(out.yaw_desired_rad, kPi / 4, 1e-12);
}

TEST(PixelDirectionGuidance, PixelRightAndDownIsTheNormalisedRay) {
  // given a balloon 320 px right and 320 px down of centre with f = 320 px: o_C = (1, 1, 1)/sqrt 3
  const PixelDirectionGuidance guidance(TestParams());
  PixelDirectionGuidance::Observation seen;
  seen.pixel_px = {640, 560};
  // when the vehicle heads east
  const auto out = guidance.Compute(LevelAt(0.0), GimbalAngles{}.R_BC(), seen);
  // then V * o_C in camera is forward, right, down in body: east, south, down in world
  const double k = 2.0 / std::sqrt(3.0);
  EXPECT_NEAR((out.o_C.v - Eigen::Vector3d(1, 1, 1) / std::sqrt(3.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((out.command.v_WB - Eigen::Vector3d(k, -k, -k)).norm(), 0.0, 1e-12);
  // and it wants to turn right by 45 degrees, saturated at the 0.5 rad/s limit
  EXPECT_NEAR(out.yaw_desired_rad, -kPi / 4, 1e-12);
  EXPECT_NEAR(out.command.yaw_rate_rad_s, -0.5, 1e-12);
}

TEST(PixelDirectionGuidance, SmallOffsetGivesProportionalYawRate) {
  const PixelDirectionGuidance guidance(TestParams());
  PixelDirectionGuidance::Observation seen;
  seen.pixel_px = {320.0 - 32.0, 240.0};  // left of centre: atan(0.1) to the left
  const auto out = guidance.Compute(LevelAt(1.0), GimbalAngles{}.R_BC(), seen);
  EXPECT_NEAR(out.yaw_desired_rad, 1.0 + std::atan(0.1), 1e-12);
  EXPECT_NEAR(out.command.yaw_rate_rad_s, std::atan(0.1), 1e-12);
  EXPECT_NEAR(out.command.v_WB.norm(), 2.0, 1e-12);
}

TEST(PixelDirectionGuidance, GimbalPitchIsRotatedIntoWorld) {
  // given a camera pitched 30 degrees down and a centred balloon
  const PixelDirectionGuidance guidance(TestParams());
  PixelDirectionGuidance::Observation seen;
  seen.pixel_px = {320, 240};
  const auto out = guidance.Compute(LevelAt(kPi / 2), GimbalAngles{kPi / 6, 0}.R_BC(), seen);
  // then it flies north and down along the optical axis
  EXPECT_NEAR((out.command.v_WB - 2.0 * Eigen::Vector3d(0, std::cos(kPi / 6), -0.5)).norm(), 0.0,
              1e-12);
}

TEST(PixelDirectionGuidance, TerminalScheduleSlowsLinearlyWithRange) {
  const PixelDirectionGuidance guidance(TestParams());
  EXPECT_DOUBLE_EQ(guidance.ScheduledSpeed_m_s(std::nullopt), 2.0);
  EXPECT_DOUBLE_EQ(guidance.ScheduledSpeed_m_s(10.0), 2.0);
  EXPECT_DOUBLE_EQ(guidance.ScheduledSpeed_m_s(6.0), 2.0);
  EXPECT_DOUBLE_EQ(guidance.ScheduledSpeed_m_s(4.0), 1.5);
  EXPECT_DOUBLE_EQ(guidance.ScheduledSpeed_m_s(2.0), 1.0);
  EXPECT_DOUBLE_EQ(guidance.ScheduledSpeed_m_s(0.5), 1.0);
}

TEST(PixelDirectionGuidance, SpikeOffsetAimsTheTipAtTheBalloon) {
  // given a spike tip 0.5 m below the camera and a centred balloon 5 m ahead
  auto params = TestParams();
  params.p_BC = {0.2, 0.0, 0.0};
  params.p_BS = {0.2, 0.0, -0.5};
  const PixelDirectionGuidance guidance(params);
  PixelDirectionGuidance::Observation seen;
  seen.pixel_px = {320, 240};
  seen.range_m = 5.0;
  const auto out = guidance.Compute(LevelAt(0.0), GimbalAngles{}.R_BC(), seen);
  // then it climbs along the line from tip to balloon: (5, 0, 0.5) normalised, at 1.75 m/s
  EXPECT_TRUE(out.spike_compensated);
  EXPECT_NEAR(out.speed_m_s, 1.75, 1e-12);
  const Eigen::Vector3d expected = 1.75 * Eigen::Vector3d(5, 0, 0.5).normalized();
  EXPECT_NEAR((out.command.v_WB - expected).norm(), 0.0, 1e-12);
}

TEST(PixelDirectionGuidance, LeadAdvancesThePixelByItsVelocityOverTimeToGo) {
  // given a balloon drifting right at 64 px/s, 4 m away (1.5 m/s: time to go 8/3 s), cap 1 s
  auto params = TestParams();
  params.lead_time_max_s = 1.0;
  const PixelDirectionGuidance guidance(params);
  PixelDirectionGuidance::Observation seen;
  seen.pixel_px = {320, 240};
  seen.pixel_velocity_px_s = {64, 0};
  seen.range_m = 4.0;
  const auto out = guidance.Compute(LevelAt(0.0), GimbalAngles{}.R_BC(), seen);
  // then it aims at the pixel 64 px right: atan(0.2) right of the heading
  EXPECT_NEAR(out.lead_time_s, 1.0, 1e-12);
  EXPECT_NEAR(out.yaw_desired_rad, -std::atan(0.2), 1e-12);
  // and close in, the lead shrinks to the time to go
  seen.range_m = 0.5;
  EXPECT_NEAR(guidance.Compute(LevelAt(0.0), GimbalAngles{}.R_BC(), seen).lead_time_s, 0.5, 1e-12);
}

TEST(PixelDirectionGuidance, OwnTurnIsNotMistakenForBalloonMotion) {
  // given a still balloon at x = px / f = 0.25 while the vehicle yaws left at 0.5 rad/s: the
  // camera turns about its -y axis, and the scene slides right at f (1 + x^2) 0.5 = 170 px/s
  auto params = TestParams();
  params.lead_time_max_s = 1.0;
  const PixelDirectionGuidance guidance(params);
  UavState state = LevelAt(0.0);
  state.w_WB_B = {0, 0, 0.5};
  PixelDirectionGuidance::Observation seen;
  seen.pixel_px = {400, 240};
  seen.pixel_velocity_px_s = {170, 0};
  // when
  const auto out = guidance.Compute(state, GimbalAngles{}.R_BC(), seen);
  // then the balloon's own motion is zero and the law aims at the pixel, not ahead of it
  EXPECT_NEAR(out.target_pixel_velocity_px_s.norm(), 0.0, 1e-9);
  EXPECT_NEAR(out.yaw_desired_rad, -std::atan(0.25), 1e-12);
  // and without the turn, the same pixel velocity is led by a full second
  state.w_WB_B.setZero();
  EXPECT_NEAR(guidance.Compute(state, GimbalAngles{}.R_BC(), seen).yaw_desired_rad,
              -std::atan((80.0 + 170.0) / 320.0), 1e-12);
}

TEST(PixelDirectionGuidance, RejectsNaNAndBadParams) {
  const PixelDirectionGuidance guidance(TestParams());
  PixelDirectionGuidance::Observation seen;
  seen.pixel_px = {std::numeric_limits<double>::quiet_NaN(), 240};
  EXPECT_THROW(guidance.Compute(LevelAt(0), GimbalAngles{}.R_BC(), seen), std::invalid_argument);
  seen.pixel_px = {320, 240};
  seen.range_m = -1.0;
  EXPECT_THROW(guidance.Compute(LevelAt(0), GimbalAngles{}.R_BC(), seen), std::invalid_argument);
  auto bad = TestParams();
  bad.focal_length_px = 0.0;
  EXPECT_THROW(PixelDirectionGuidance{bad}, std::invalid_argument);
  bad = TestParams();
  bad.terminal_range_m = 10.0;
  EXPECT_THROW(PixelDirectionGuidance{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace talon::control
