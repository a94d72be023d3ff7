// TiltWindEstimate: the wind from the tilt of the thrust axis, against poses made from the
// steady-flight balance of an M600's drag and weight and from plain geometry.
#include "nodes/mission/tilt_wind_estimate.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace talon::nodes {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// The drag tilt of the airframe the estimate's defaults describe, written from its physics:
/// 9.5 kg, rotor drag 0.3 N per m/s, body drag 0.5 rho Cd A |u_i| u_i per body axis with
/// rho 1.225, Cd 1, A 0.25 m^2; scaled by s. The poses below head along +x.
Eigen::Vector2d DragTilt(const Eigen::Vector2d& u_W, double s = 1.0) {
  const double weight_N = 9.5 * 9.81;
  const Eigen::Vector2d body_drag_N = 0.5 * 1.225 * 1.0 * 0.25 * u_W.cwiseAbs().cwiseProduct(u_W);
  return s * (0.3 * u_W + body_drag_N) / weight_N;
}

/// The airspeed held still that the drag tilt tilt_W asks for: per body axis the root of
/// (c1 + c2 |u|) u = tilt.
Eigen::Vector2d HoverAirspeed_W(const Eigen::Vector2d& tilt_W) {
  const double weight_N = 9.5 * 9.81;
  const double c1 = 0.3 / weight_N, c2 = 0.5 * 1.225 * 0.25 / weight_N;
  Eigen::Vector2d u_W;
  for (int axis = 0; axis < 2; ++axis) {
    const double t = std::abs(tilt_W(axis));
    u_W(axis) = std::copysign((-c1 + std::sqrt(c1 * c1 + 4.0 * c2 * t)) / (2.0 * c2), tilt_W(axis));
  }
  return u_W;
}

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

/// Flies steadily at v_WB in wind w_W for duration_s at 50 Hz, as a vehicle whose drag is s
/// times the M600's leans, its estimate off by lean_error_W; returns the time reached.
double FlySteady(TiltWindEstimate& wind, double start_s, double duration_s,
                 const Eigen::Vector2d& v_W, const Eigen::Vector2d& w_W, double s = 1.0,
                 const Eigen::Vector2d& lean_error_W = {0.0, 0.0}) {
  const Eigen::Vector2d tilt_W = DragTilt(v_W - w_W, s) + lean_error_W;
  double t = start_s;
  for (; t < start_s + duration_s; t += 0.02)
    wind.Update(Leaning(t, tilt_W, Eigen::Vector3d(v_W.x(), v_W.y(), 0.0)));
  return t;
}

double AngleBetween(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

TEST(TiltWindEstimate, HoveringLeaningUpwindTellsTheOppositeDirectionAsDownwind) {
  // A 4 m/s wind from 30 degrees (toward 210), the body heading +x: hovering 10 s, the
  // vehicle leans into it by 1.9 degrees, toward 23 degrees (per body axis the larger part of
  // the airspeed drags more than in proportion).
  const Eigen::Vector2d w_W = -4.0 * Eigen::Vector2d(std::cos(30 * kDeg), std::sin(30 * kDeg));
  ASSERT_NEAR(DragTilt(-w_W).norm(), std::sin(2 * kDeg), 2e-3);
  TiltWindEstimate wind;
  FlySteady(wind, StandLevel(wind), 10.0, Eigen::Vector2d::Zero(), w_W);
  const auto downwind = wind.downwind_W();
  ASSERT_TRUE(downwind.has_value());
  EXPECT_LT(AngleBetween(*downwind, w_W), 0.5 * kDeg);
  // Holding still, the tilt is the drag of the wind's own speed on the prior's curve (a
  // little less: hovering cannot tell the drag's scale from the wind's speed, and the priors
  // share the tilt between them).
  EXPECT_NEAR(wind.wind_W_m_s().norm(), w_W.norm(), 0.15);
}

TEST(TiltWindEstimate, HoveringThenCruisingIntoTheWindTellsItsSpeed) {
  // Drag grows faster than the airspeed: 2.4 times the slope at 5 m/s as at 1 m/s. A
  // straight line through the hover (the wind's speed on the shallow part of the curve) and
  // a lane into the wind (the steep part) reads this 2.7 m/s wind at about half its speed.
  const Eigen::Vector2d w_W(-2.5, 1.0);
  TiltWindEstimate wind;
  double t = FlySteady(wind, StandLevel(wind), 10.0, Eigen::Vector2d::Zero(), w_W);
  t = FlySteady(wind, t, 30.0, Eigen::Vector2d(3.0, 0.0), w_W);
  EXPECT_NEAR(wind.wind_W_m_s().x(), w_W.x(), 0.1);
  EXPECT_NEAR(wind.wind_W_m_s().y(), w_W.y(), 0.1);
  EXPECT_NEAR(wind.drag_scale(), 1.0, 0.05);
}

TEST(TiltWindEstimate, TheBodyDragIsPerAxis) {
  // Lanes at 2 m/s along +x and back (the body heading along them) in a wind of 2.8 m/s
  // along the lane and 1 m/s across it: into the wind the body drag across the lane is
  // 0.5 rho Cd A 1^2, 0.43 of 0.5 rho Cd A |u| 1 with |u| = 4.9 m/s.
  const Eigen::Vector2d w_W(-2.8, 1.0);
  TiltWindEstimate wind;
  double t = FlySteady(wind, StandLevel(wind), 30.0, Eigen::Vector2d(2.0, 0.0), w_W);
  FlySteady(wind, t, 30.0, Eigen::Vector2d(-2.0, 0.0), w_W);
  EXPECT_NEAR(wind.wind_W_m_s().x(), w_W.x(), 0.05);
  EXPECT_NEAR(wind.wind_W_m_s().y(), w_W.y(), 0.05);
  // The model's own drag is the airframe's, per axis and heading.
  const Eigen::Vector2d u_W(4.8, -1.0);
  EXPECT_NEAR((wind.DragTilt(u_W, Eigen::Vector2d::UnitX(), 1.0) - DragTilt(u_W)).norm(), 0.0,
              0.01 * DragTilt(u_W).norm());
  const Eigen::Vector2d heading_W(0.0, 1.0);  // the body turned to +y: the axes swap
  EXPECT_NEAR((wind.DragTilt(u_W, heading_W, 1.0) - DragTilt(u_W)).norm(), 0.0,
              0.01 * DragTilt(u_W).norm());
}

TEST(TiltWindEstimate, OneLaneTellsTheWindAcrossItAndThePriorDragAlongIt) {
  // 3 m/s toward 60 deg; the vehicle's own drag is the prior's; 20 s along +x at 2 m/s.
  const Eigen::Vector2d w_W = 3.0 * Eigen::Vector2d(std::cos(60 * kDeg), std::sin(60 * kDeg));
  TiltWindEstimate wind;
  FlySteady(wind, StandLevel(wind), 20.0, Eigen::Vector2d(2.0, 0.0), w_W);
  const auto downwind = wind.downwind_W();
  ASSERT_TRUE(downwind.has_value());
  EXPECT_LT(AngleBetween(*downwind, w_W), 2 * kDeg);
  EXPECT_NEAR((wind.wind_W_m_s() - w_W).norm(), 0.0, 0.05);
}

TEST(TiltWindEstimate, TwoHeadingsMeasureADragAThirdOffThePrior) {
  // The vehicle's drag is 1.5 times the prior's: one lane each way along x, then one along
  // y, separate the drag from the wind, weakly: a drag curve nearly quadratic in the
  // airspeed reads a larger drag in a lighter wind almost as well, and the prior's pull on s
  // (1.5 is 1.25 of its spreads off) holds it at 1.37, the wind 9 % fast.
  const double s = 1.5;
  const Eigen::Vector2d w_W(-2.0, 1.0);
  TiltWindEstimate wind;
  double t = FlySteady(wind, StandLevel(wind), 30.0, Eigen::Vector2d(2.0, 0.0), w_W, s);
  t = FlySteady(wind, t, 30.0, Eigen::Vector2d(-2.0, 0.0), w_W, s);
  FlySteady(wind, t, 30.0, Eigen::Vector2d(0.0, 2.0), w_W, s);
  EXPECT_GT(wind.drag_scale(), 1.3);
  EXPECT_LT(wind.drag_scale(), s);
  EXPECT_NEAR(wind.wind_W_m_s().norm(), w_W.norm(), 0.1 * w_W.norm());
  ASSERT_TRUE(wind.downwind_W().has_value());
  EXPECT_LT(AngleBetween(*wind.downwind_W(), w_W), 3 * kDeg);
}

TEST(TiltWindEstimate, TheLeanErrorMeasuredStandingIsTakenOutOfTheFlight) {
  // The estimate leans 0.5 deg wrongly toward -y: in a 3 m/s wind toward 45 deg (a drag tilt
  // of 0.0142 rad on each body axis) that alone would turn the direction by 9 deg.
  const Eigen::Vector2d w_W = 3.0 * Eigen::Vector2d(std::cos(45 * kDeg), std::sin(45 * kDeg));
  const Eigen::Vector2d lean_error_W(0.0, -std::sin(0.5 * kDeg));
  TiltWindEstimate calibrated;
  const double t = StandLevel(calibrated, lean_error_W);
  FlySteady(calibrated, t, 20.0, Eigen::Vector2d::Zero(), w_W, 1.0, lean_error_W);
  ASSERT_TRUE(calibrated.downwind_W().has_value());
  EXPECT_LT(AngleBetween(*calibrated.downwind_W(), w_W), 0.5 * kDeg);

  // Lifted off without standing still first, nothing measured it: the error reads as wind,
  // the wind whose drag is the tilt held.
  TiltWindEstimate uncalibrated;
  uncalibrated.Update(Leaning(0.0, Eigen::Vector2d::Zero(), Eigen::Vector3d(0, 0, 1.0), 0.0));
  FlySteady(uncalibrated, 0.02, 20.0, Eigen::Vector2d::Zero(), w_W, 1.0, lean_error_W);
  const Eigen::Vector2d told_W = uncalibrated.wind_W_m_s();
  const Eigen::Vector2d read_W = -HoverAirspeed_W(DragTilt(-w_W) + lean_error_W);
  EXPECT_GT(AngleBetween(read_W, w_W), 8 * kDeg);
  EXPECT_LT(AngleBetween(told_W, read_W), 0.5 * kDeg);
}

TEST(TiltWindEstimate, TooLittleTiltOrTooShortAFlightTellsNothing) {
  TiltWindEstimate calm;
  const double t_calm = StandLevel(calm);
  for (int i = 0; i < 1000; ++i)
    calm.Update(Leaning(t_calm + 0.02 * i, Eigen::Vector2d(std::sin(0.3 * kDeg), 0.0),
                        Eigen::Vector3d::Zero()));
  // 0.3 deg reads as 1.1 m/s, a direction the calibrated lean error leaves untold.
  EXPECT_FALSE(calm.downwind_W().has_value());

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
  // the acceleration plus the drag's tilt. Taken for drag, a / g alone would read as
  // 6.1 m/s of wind from ahead (the airspeed whose drag tilts it by 0.08 rad).
  TiltWindEstimate wind;
  const double start_s = StandLevel(wind);
  const double a_m_s2 = 0.8;
  for (int i = 0; i < 150; ++i) {
    const double t = start_s + 0.02 * i;
    const double v_m_s = a_m_s2 * (t - start_s);
    wind.Update(Leaning(t, Eigen::Vector2d(a_m_s2 / 9.81, 0.0) + DragTilt({v_m_s, 0.0}),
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
