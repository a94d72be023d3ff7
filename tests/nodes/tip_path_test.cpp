// TipPath against closed-form distances, and the tip MissionContext follows: the airframe's
// spike tip carried by the pose's yaw and pitch, not the body's origin.
#include "nodes/mission/tip_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "mission_test_support.hpp"

namespace talon::nodes {
namespace {

TEST(TipPath, TheDistanceIsToTheSegmentsBetweenThePoints) {
  TipPath path;
  EXPECT_EQ(path.DistanceTo_m({0.0, 0.0, 0.0}), std::numeric_limits<double>::infinity());
  path.Add({0.0, 0.0, 4.0});
  EXPECT_DOUBLE_EQ(path.DistanceTo_m({3.0, 0.0, 0.0}), 5.0);  // one point: to it
  path.Add({4.0, 0.0, 4.0});
  // Beside the segment's middle, 0.5 m off it; past its end, to the end point (3-4-5).
  EXPECT_NEAR(path.DistanceTo_m({2.0, 0.5, 4.0}), 0.5, 1e-12);
  EXPECT_NEAR(path.DistanceTo_m({7.0, 4.0, 4.0}), 5.0, 1e-12);
  path.Restart();
  EXPECT_EQ(path.size(), 0u);
  EXPECT_EQ(path.DistanceTo_m({2.0, 0.5, 4.0}), std::numeric_limits<double>::infinity());
}

TEST(TipPath, KeepsNoPointNearerTheLastThanItsStepNorOneNotFiniteNorTooMany) {
  TipPath path;
  path.Add({0.0, 0.0, 0.0});
  path.Add({0.5 * TipPath::kMinStep_m, 0.0, 0.0});
  path.Add({std::nan(""), 0.0, 0.0});
  EXPECT_EQ(path.size(), 1u);
  for (std::size_t k = 1; k < TipPath::kMaxPoints + 10; ++k)
    path.Add({0.1 * static_cast<double>(k), 0.0, 0.0});
  EXPECT_EQ(path.size(), TipPath::kMaxPoints);
  // The first points are the approach: kept; the ones past the cap are not.
  EXPECT_NEAR(path.DistanceTo_m({0.0, 1.0, 0.0}), 1.0, 1e-12);
  EXPECT_NEAR(path.DistanceTo_m({500.0, 0.0, 0.0}), 500.0 - 409.5, 1e-9);
}

class TipOfTheAirframe : public test::MissionContextTest {};

TEST_F(TipOfTheAirframe, IsTheSpikeTipCarriedByTheYawAndPitchOfThePose) {
  // Given: the M600's tip 1.75 m ahead of the body, a balloon at (10, 24, 2.7) seen facing
  // +y, and an approach at it.
  description_.p_BS = Eigen::Vector3d(1.75, 0.0, 0.0);
  UseSetup(MissionSetup{});
  const Eigen::Vector3d p_WT(10.0, 24.0, 2.7);
  SetPose(Eigen::Vector3d(10.0, 20.0, 3.0), 0.5 * std::numbers::pi, 0.0);
  Frame({Seen(p_WT, 1)});
  const int id = context().world_model().balloons().front().id;
  context().RecordApproach(id, Belief(id).p_W);
  ASSERT_NEAR((Belief(id).p_W - p_WT).norm(), 0.0, 1e-6);

  // When: the body, facing +y pitched 10 degrees nose down, puts the tip on the balloon.
  const double pitch_rad = 10.0 * std::numbers::pi / 180.0;
  PoseEstimate pitched = pose_;
  pitched.q_WB = Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY());
  pitched.p_WB = p_WT - 1.75 * Eigen::Vector3d(0.0, std::cos(pitch_rad), -std::sin(pitch_rad));
  pitched.time_s = 0.1;
  context().SetVehicle(pitched, PlatformHealth{});

  // Then: the tip met it; level at the same place the tip would have passed 2 x 1.75 sin 5 deg
  // off (the chord between the two tips).
  EXPECT_NEAR(context().TipMissSinceApproach_m(id), 0.0, 1e-6);
  SetPose(pitched.p_WB, 0.5 * std::numbers::pi, 0.2);
  context().RecordApproach(id, Belief(id).p_W);
  EXPECT_NEAR(context().TipMissSinceApproach_m(id), 2.0 * 1.75 * std::sin(0.5 * pitch_rad), 1e-6);
}

}  // namespace
}  // namespace talon::nodes
