#include "sim/autopilot.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/imu_params.hpp"
#include "sim/world.hpp"
#include "test_scenarios.hpp"

namespace talon::sim {
namespace {

struct StepResponse {
  double settling_time_s = 0.0;
  double max_tilt_rad = 0.0;
  double max_speed_m_s = 0.0;
  double max_accel_m_s2 = 0.0;
  double final_error_m_s = 0.0;
};

// Flies a velocity step from hover and measures how it settles: the last time the chosen
// velocity component is outside the band max(5 % of the step, 0.1 m/s) around the target.
StepResponse MeasureStep(const Eigen::Vector3d& v_target_W, int axis, CommandFrame frame,
                         double yaw_rad, double duration_s) {
  // A large arena, so that no net ends the flight early.
  Scenario scenario = testing::HoveringUav({500, 500, 10}, yaw_rad);
  scenario.arena.length_m = 1000.0;
  scenario.arena.width_m = 1000.0;
  World world(scenario);
  // The navigation filter learns its vertical accelerometer bias over its first seconds: a
  // step from a filter 2 s old would measure that learning, not the loops.
  world.StepFor(20.0);
  VelocityCommand command;
  command.v = v_target_W;
  command.frame = frame;
  world.SetCommand(0, command);
  const Eigen::Vector3d target_W =
      frame == CommandFrame::kBody
          ? Eigen::Vector3d(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * v_target_W)
          : v_target_W;
  const double band = std::max(0.05 * target_W(axis), 0.1);
  StepResponse response;
  const double t0 = world.time_s();
  Eigen::Vector3d v_previous = world.true_state(0).v_WB;
  double t_previous = t0;
  while (world.time_s() - t0 < duration_s) {
    world.Step();
    const MultirotorState& s = world.true_state(0);
    const double t = world.time_s() - t0;
    if (std::abs(s.v_WB(axis) - target_W(axis)) > band) response.settling_time_s = t;
    const double tilt = std::acos(std::clamp((s.q_WB * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
    response.max_tilt_rad = std::max(response.max_tilt_rad, tilt);
    response.max_speed_m_s = std::max(response.max_speed_m_s, s.v_WB.norm());
    // Acceleration over 0.1 s windows: what the limit is about, not rotor ripple.
    if (world.time_s() - t_previous >= 0.1 - 1e-9) {
      const Eigen::Vector3d a = (s.v_WB - v_previous) / (world.time_s() - t_previous);
      response.max_accel_m_s2 =
          std::max(response.max_accel_m_s2, axis == 2 ? std::abs(a.z()) : a.head<2>().norm());
      v_previous = s.v_WB;
      t_previous = world.time_s();
    }
  }
  response.final_error_m_s = (world.true_state(0).v_WB - target_W).norm();
  return response;
}

// The autopilot limits the tilt it believes: the true tilt may exceed the limit by the
// estimate's tilt error, |b_a| / g for an accelerometer bias b_a (three sigma of it here).
double TrueTiltLimit_rad(const AutopilotParams& limits) {
  return limits.max_tilt_rad + 3.0 * ImuParams{}.accel_bias_std_m_s2 / 9.81;
}

TEST(Autopilot, HorizontalVelocityStepSettlesWithinStatedTimeAndLimits) {
  // given an M600 hovering in still air, when it is commanded 6 m/s east
  const AutopilotParams limits;
  const StepResponse r = MeasureStep({6, 0, 0}, 0, CommandFrame::kWorld, 0.0, 15.0);
  // then it settles within the stated time, never tilting (but for the estimate's tilt
  // error), speeding or accelerating past its limits (a 10 % margin on the acceleration,
  // measured over 0.1 s)
  const double stated_s = Autopilot::StatedSettlingTime_s(limits, 6.0, true);
  RecordProperty("settling_time_s", std::to_string(r.settling_time_s));
  RecordProperty("stated_s", std::to_string(stated_s));
  std::printf(
      "horizontal 6 m/s step: settled in %.3f s (stated %.3f s), max tilt %.2f deg, "
      "max accel %.2f m/s^2\n",
      r.settling_time_s, stated_s, r.max_tilt_rad * 180 / M_PI, r.max_accel_m_s2);
  EXPECT_GT(r.settling_time_s, 6.0 / limits.max_horizontal_accel_m_s2 - 0.5);
  EXPECT_LE(r.settling_time_s, stated_s);
  EXPECT_LE(r.max_tilt_rad, TrueTiltLimit_rad(limits));
  EXPECT_LE(r.max_speed_m_s, 6.0 * 1.05);
  EXPECT_LE(r.max_accel_m_s2, 1.1 * limits.max_horizontal_accel_m_s2);
  EXPECT_LT(r.final_error_m_s, 0.05);
}

TEST(Autopilot, VerticalVelocityStepSettlesWithinStatedTime) {
  const AutopilotParams limits;
  const StepResponse r = MeasureStep({0, 0, 2}, 2, CommandFrame::kWorld, 0.0, 6.0);
  const double stated_s = Autopilot::StatedSettlingTime_s(limits, 2.0, false);
  std::printf("vertical 2 m/s step: settled in %.3f s (stated %.3f s), final error %.4f m/s\n",
              r.settling_time_s, stated_s, r.final_error_m_s);
  EXPECT_LE(r.settling_time_s, stated_s);
  EXPECT_LE(r.max_accel_m_s2, 1.1 * limits.max_vertical_accel_m_s2);
  EXPECT_LT(r.final_error_m_s, 0.05);
}

TEST(Autopilot, ClampsCommandToSpeedLimit) {
  const AutopilotParams limits;
  const StepResponse r = MeasureStep({30, 0, 0}, 0, CommandFrame::kWorld, 0.0, 12.0);
  EXPECT_LE(r.max_speed_m_s, limits.max_horizontal_speed_m_s * 1.03);
  EXPECT_LE(r.max_tilt_rad, TrueTiltLimit_rad(limits));
}

TEST(Autopilot, BodyFrameCommandIsTurnedByTheHeading) {
  // given a UAV heading north (yaw 90 deg), when asked 3 m/s forward in its body frame,
  // then it flies north
  const StepResponse r = MeasureStep({3, 0, 0}, 1, CommandFrame::kBody, M_PI / 2, 8.0);
  EXPECT_LT(r.final_error_m_s, 0.05);
}

TEST(Autopilot, FollowsYawRate) {
  World world(testing::HoveringUav({20, 20, 10}));
  VelocityCommand command;
  command.yaw_rate_rad_s = 0.5;
  world.SetCommand(0, command);
  world.StepFor(2.0);
  // after the spin-up the heading turns at the commanded rate
  const double yaw_before = world.true_state(0).Yaw_rad();
  world.StepFor(1.0);
  const double turned = std::remainder(world.true_state(0).Yaw_rad() - yaw_before, 2 * M_PI);
  EXPECT_NEAR(turned, 0.5, 0.01);
  EXPECT_NEAR(world.true_state(0).p_WB.z(), 10.0, 0.1);
}

}  // namespace
}  // namespace talon::sim
