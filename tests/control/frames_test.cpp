#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <type_traits>

#include "control/frames/angles.hpp"
#include "control/frames/attitude.hpp"
#include "control/frames/gimbal_angles.hpp"
#include "control/frames/rotation.hpp"

namespace talon::control {
namespace {

constexpr double kPi = std::numbers::pi;

void ExpectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected) {
  EXPECT_NEAR((actual - expected).norm(), 0.0, 1e-12)
      << "actual " << actual.transpose() << " expected " << expected.transpose();
}

// A frame mix-up must not compile: R_WB applies to body vectors only, and composes only with
// rotations into body.
template <class R, class V>
concept Applies = requires(R r, V v) {
  r* v;
};
static_assert(Applies<Rotation<World, Body>, FrameVector<Body>>);
static_assert(!Applies<Rotation<World, Body>, FrameVector<Camera>>);
static_assert(Applies<Rotation<World, Body>, Rotation<Body, Camera>>);
static_assert(!Applies<Rotation<World, Body>, Rotation<World, Camera>>);
static_assert(std::is_same_v<decltype(Rotation<World, Body>() * Rotation<Body, Camera>()),
                             Rotation<World, Camera>>);

TEST(Attitude, YawOfNinetyDegreesTurnsBodyForwardToNorth) {
  // given a level vehicle heading north
  const Attitude attitude{0.0, 0.0, kPi / 2};
  // when its forward, left and up axes are expressed in world
  const Rotation<World, Body> R_WB = attitude.R_WB();
  // then forward is north, left is west, up is up
  ExpectNear((R_WB * FrameVector<Body>(1, 0, 0)).v, {0, 1, 0});
  ExpectNear((R_WB * FrameVector<Body>(0, 1, 0)).v, {-1, 0, 0});
  ExpectNear((R_WB * FrameVector<Body>(0, 0, 1)).v, {0, 0, 1});
  EXPECT_NEAR(Attitude::YawOf(R_WB), kPi / 2, 1e-12);
}

TEST(Attitude, PositivePitchPutsTheNoseDown) {
  const Attitude attitude{0.0, 0.3, 0.0};
  const Eigen::Vector3d forward_W = (attitude.R_WB() * FrameVector<Body>(1, 0, 0)).v;
  ExpectNear(forward_W, {std::cos(0.3), 0.0, -std::sin(0.3)});
}

TEST(Attitude, PositiveRollLowersTheRightSide) {
  const Attitude attitude{0.2, 0.0, 0.0};
  // Right is body -y; rolling about forward by +0.2 lifts left, so right goes down.
  const Eigen::Vector3d right_W = (attitude.R_WB() * FrameVector<Body>(0, -1, 0)).v;
  ExpectNear(right_W, {0.0, -std::cos(0.2), -std::sin(0.2)});
}

TEST(Attitude, YawOfRecoversYawDespiteRollAndPitch) {
  const Attitude attitude{0.1, -0.2, -2.5};
  EXPECT_NEAR(Attitude::YawOf(attitude.R_WB()), -2.5, 1e-12);
}

TEST(GimbalAngles, ZeroAnglesLookForwardWithImageRightToBodyRight) {
  const Rotation<Body, Camera> R_BC = GimbalAngles{}.R_BC();
  ExpectNear((R_BC * FrameVector<Camera>(0, 0, 1)).v, {1, 0, 0});   // optical axis forward
  ExpectNear((R_BC * FrameVector<Camera>(1, 0, 0)).v, {0, -1, 0});  // image right is right
  ExpectNear((R_BC * FrameVector<Camera>(0, 1, 0)).v, {0, 0, -1});  // image down is down
  EXPECT_NEAR(R_BC.matrix().determinant(), 1.0, 1e-12);
}

TEST(GimbalAngles, PitchDownTiltsTheOpticalAxisDown) {
  const Rotation<Body, Camera> R_BC = GimbalAngles{kPi / 6, 0.0}.R_BC();
  ExpectNear((R_BC * FrameVector<Camera>(0, 0, 1)).v, {std::cos(kPi / 6), 0, -std::sin(kPi / 6)});
  // Tilting about the left axis leaves image right along body right.
  ExpectNear((R_BC * FrameVector<Camera>(1, 0, 0)).v, {0, -1, 0});
}

TEST(GimbalAngles, YawLeftThenPitchDown) {
  const Rotation<Body, Camera> R_BC = GimbalAngles{kPi / 4, kPi / 2}.R_BC();
  const double c = std::cos(kPi / 4);
  ExpectNear((R_BC * FrameVector<Camera>(0, 0, 1)).v, {0, c, -c});  // looking left and down
}

TEST(Rotation, CameraToWorldIsTheReferenceDesignsR1R2) {
  // given a vehicle heading west (yaw pi) and a camera pitched 90 degrees down
  const Rotation<World, Body> R_WB = Attitude{0, 0, kPi}.R_WB();
  const Rotation<Body, Camera> R_BC = GimbalAngles{kPi / 2, 0}.R_BC();
  // when composed, V_f = R1 R2 V_c
  const Rotation<World, Camera> R_WC = R_WB * R_BC;
  // then the optical axis points straight down and image up (camera -y) points west
  ExpectNear((R_WC * FrameVector<Camera>(0, 0, 1)).v, {0, 0, -1});
  ExpectNear((R_WC * FrameVector<Camera>(0, -1, 0)).v, {-1, 0, 0});
  ExpectNear((R_WC.Inverse() * FrameVector<World>(0, 0, -1)).v, {0, 0, 1});
}

TEST(Rotation, FromQuaternionMatchesAngleAxis) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  const Rotation<World, Body> R_WB(q);
  EXPECT_NEAR(Attitude::YawOf(R_WB), 0.7, 1e-12);
}

TEST(Angles, WrapAngleTakesTheShortWayRound) {
  EXPECT_NEAR(WrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(0.25), 0.25, 1e-15);
  EXPECT_NEAR(WrapAngle(10 * kPi + 0.1), 0.1, 1e-9);
  EXPECT_NEAR(DegToRad(180.0), kPi, 1e-15);
  EXPECT_NEAR(RadToDeg(kPi / 2), 90.0, 1e-12);
}

}  // namespace
}  // namespace talon::control
