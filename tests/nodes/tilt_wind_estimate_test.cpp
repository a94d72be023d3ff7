// TiltWindEstimate: the wind from the tilt of the thrust axis, against poses made from the
// steady-flight balance it assumes (t = k (v - w)) and from plain geometry.
#include "nodes/mission/tilt_wind_estimate.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace talon::nodes {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// A pose whose thrust axis leans by the horizontal vector tilt_W (its length the sine of
/// the tilt), moving at v_WB, at height_m.
PoseEstimate Leaning(double time_s, const Eigen::Vector2d& tilt_W, const Eigen::Vector3d& v_WB,
                     double height_m = 4.0) {
  PoseEstimate pose;
  pose.time_s = time_s;
  pose.p_WB = Eigen::Vector3d(0.0, 0.0, height_m);
  pose.v_WB = v_WB;
  const Eigen::Vector3d axis_W(tilt_W.x(), tilt_W.y(), std::sqrt(1.0 - tilt_W.squaredNorm()));
  pose.q_WB = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis_W);
  return pose;
}

/// Stands level on the ground at height 0 for 1 s at 50 Hz, the estimate leaning by
/// lean_error_W; returns the time reached.
double StandLevel(TiltWindEstimate& wind, const Eigen::Vector2d& lean_error_W = {0.0, 0.0}) {
  double t = 0.0;
  for (; t < 1.0; t += 0.02)
    wind.Update(Leaning(t, lean_error_W, Eigen::Vector3d::Zero(), 0.0));
  return t;
}

/// Flies steadily at v_WB in wind w_W for duration_s at 50 Hz, as a vehicle whose tilt per
/// m/s of airspeed is k leans, its estimate off by lean_error_W; returns the time reached.
double FlySteady(TiltWindEstimate& wind, double start_s, double duration_s,
                 const Eigen::Vector2d& v_W, const Eigen::Vector2d& w_W, double k,
                 const Eigen::Vector2d& lean_error_W = {0.0, 0.0}) {
  const Eigen::Vector2d tilt_W = k * (v_W - w_W) + lean_error_W;
  double t = start_s;
  for (; t < start_s + duration_s; t += 0.02)
    wind.Update(Leaning(t, tilt_W, Eigen::Vector3d(v_W.x(), v_W.y(), 0.0)));
  return t;
}

double AngleBetween(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

TEST(TiltWindEstimate, HoveringLeaningUpwindTellsTheOppositeDirectionAsDownwind) {
  TiltWindEstimate wind;
  const double t = StandLevel(wind);
  // Leaning 2 degrees toward 30 degrees (where the wind comes from) for 10 s.
  const Eigen::Vector2d toward(std::cos(30 * kDeg), std::sin(30 * kDeg));
  for (int i = 0; i < 500; ++i)
    wind.Update(Leaning(t + 0.02 * i, std::sin(2 * kDeg) * toward, Eigen::Vector3d::Zero()));
  const auto downwind = wind.downwind_W();
  ASSERT_TRUE(downwind.has_value());
  EXPECT_NEAR(downwind->x(), -toward.x(), 1e-3);
  EXPECT_NEAR(downwind->y(), -toward.y(), 1e-3);
  // Holding still measures b = k w alone: the speed is b over the prior k, 0.008 rad/(m/s).
  EXPECT_NEAR(wind.wind_W_m_s().norm(), std::sin(2 * kDeg) / 0.008, 0.05);
}

TEST(TiltWindEstimate, OneLaneTellsTheWindAcrossItAndThePriorGainAlongIt) {
  // 3 m/s toward 60 deg; the vehicle's own k is the prior's; 20 s along +x at 2 m/s.
  const double k = 0.008;
  const Eigen::Vector2d w_W = 3.0 * Eigen::Vector2d(std::cos(60 * kDeg), std::sin(60 * kDeg));
  TiltWindEstimate wind;
  FlySteady(wind, StandLevel(wind), 20.0, Eigen::Vector2d(2.0, 0.0), w_W, k);
  const auto downwind = wind.downwind_W();
  ASSERT_TRUE(downwind.has_value());
  EXPECT_LT(AngleBetween(*downwind, w_W), 2 * kDeg);
  EXPECT_NEAR((wind.wind_W_m_s() - w_W).norm(), 0.0, 0.05);
}

TEST(TiltWindEstimate, TwoHeadingsMeasureTheGainAThirdOffThePrior) {
  // The vehicle's k is 1.5 times the prior's: one lane each way along x, then one along y,
  // separate k from b; the solution comes to the true k and w, but for the prior's pull
  // (its information is a few percent of the flight's).
  const double k = 0.012;
  const Eigen::Vector2d w_W(-2.0, 1.0);
  TiltWindEstimate wind;
  double t = FlySteady(wind, StandLevel(wind), 30.0, Eigen::Vector2d(2.0, 0.0), w_W, k);
  t = FlySteady(wind, t, 30.0, Eigen::Vector2d(-2.0, 0.0), w_W, k);
  FlySteady(wind, t, 30.0, Eigen::Vector2d(0.0, 2.0), w_W, k);
  EXPECT_NEAR(wind.tilt_per_airspeed_rad_per_m_s(), k, 5e-4);
  EXPECT_NEAR(wind.wind_W_m_s().x(), w_W.x(), 0.05);
  EXPECT_NEAR(wind.wind_W_m_s().y(), w_W.y(), 0.05);
  ASSERT_TRUE(wind.downwind_W().has_value());
  EXPECT_LT(AngleBetween(*wind.downwind_W(), w_W), 1 * kDeg);
}

TEST(TiltWindEstimate, TheLeanErrorMeasuredStandingIsTakenOutOfTheFlight) {
  // The estimate leans 0.5 deg wrongly toward -y: in a 2 m/s wind along +x that alone would
  // turn the direction by atan(0.0087 / 0.016) = 29 deg.
  const double k = 0.008;
  const Eigen::Vector2d w_W(2.0, 0.0);
  const Eigen::Vector2d lean_error_W(0.0, -std::sin(0.5 * kDeg));
  TiltWindEstimate calibrated;
  const double t = StandLevel(calibrated, lean_error_W);
  FlySteady(calibrated, t, 20.0, Eigen::Vector2d::Zero(), w_W, k, lean_error_W);
  ASSERT_TRUE(calibrated.downwind_W().has_value());
  EXPECT_LT(AngleBetween(*calibrated.downwind_W(), w_W), 0.5 * kDeg);

  // Lifted off without standing still first, nothing measured it: the error reads as wind
  // across, atan(0.0087 / 0.016) = 29 deg off.
  TiltWindEstimate uncalibrated;
  uncalibrated.Update(Leaning(0.0, Eigen::Vector2d::Zero(), Eigen::Vector3d(0, 0, 1.0), 0.0));
  FlySteady(uncalibrated, 0.02, 20.0, Eigen::Vector2d::Zero(), w_W, k, lean_error_W);
  const Eigen::Vector2d told_W = uncalibrated.wind_W_m_s();
  EXPECT_NEAR(std::atan2(told_W.y(), told_W.x()), std::atan2(-lean_error_W.y(), k * w_W.x()),
              0.5 * kDeg);
}

TEST(TiltWindEstimate, TooLittleTiltOrTooShortAFlightTellsNothing) {
  TiltWindEstimate calm;
  const double t_calm = StandLevel(calm);
  for (int i = 0; i < 1000; ++i)
    calm.Update(Leaning(t_calm + 0.02 * i, Eigen::Vector2d(std::sin(0.3 * kDeg), 0.0),
                        Eigen::Vector3d::Zero()));
  EXPECT_FALSE(calm.downwind_W().has_value());  // 0.3 deg is IMU bias, not wind

  TiltWindEstimate brief;
  const double t_brief = StandLevel(brief);
  for (int i = 0; i < 50; ++i)
    brief.Update(Leaning(t_brief + 0.02 * i, Eigen::Vector2d(std::sin(3 * kDeg), 0.0),
                         Eigen::Vector3d::Zero()));
  EXPECT_FALSE(brief.downwind_W().has_value());  // 1 s: not one window of steady flight
}

TEST(TiltWindEstimate, StandingOnTheGroundIsNotFlight) {
  TiltWindEstimate wind;
  for (int i = 0; i < 1000; ++i)
    wind.Update(Leaning(0.02 * i, Eigen::Vector2d(0.01, 0.0), Eigen::Vector3d::Zero(), 0.0));
  EXPECT_EQ(wind.observed_s(), 0.0);
  EXPECT_FALSE(wind.downwind_W().has_value());
}

TEST(TiltWindEstimate, TheTiltOfAccelerationIsNotTakenForWind) {
  // Calm air, accelerating at 0.8 m/s^2 along x from rest: the thrust leans by a / g for
  // the acceleration plus k v for the drag. Taken for drag, a / g alone would read as
  // 0.8 / 9.81 / 0.008 = 10 m/s of wind from ahead.
  TiltWindEstimate wind;
  const double start_s = StandLevel(wind);
  const double a_m_s2 = 0.8;
  const double k = 0.008;
  for (int i = 0; i < 150; ++i) {
    const double t = start_s + 0.02 * i;
    const double v_m_s = a_m_s2 * (t - start_s);
    wind.Update(Leaning(t, Eigen::Vector2d(a_m_s2 / 9.81 + k * v_m_s, 0.0),
                        Eigen::Vector3d(v_m_s, 0.0, 0.0)));
  }
  EXPECT_GT(wind.observed_s(), 1.0);
  EXPECT_FALSE(wind.downwind_W().has_value());
  EXPECT_LT(wind.wind_W_m_s().norm(), 0.1);
}

TEST(TiltWindEstimate, TurningHardIsLeftOut) {
  TiltWindEstimate wind;
  const double start_s = StandLevel(wind);
  // 2 m/s^2 along x: past max_acceleration_m_s2, none of it is taken in.
  for (int i = 0; i < 150; ++i)
    wind.Update(
        Leaning(start_s + 0.02 * i, Eigen::Vector2d(0.2, 0.0), Eigen::Vector3d(0.04 * i, 0, 0)));
  EXPECT_EQ(wind.observed_s(), 0.0);
}

}  // namespace
}  // namespace talon::nodes
