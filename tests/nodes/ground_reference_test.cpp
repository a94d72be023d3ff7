// The mission measures where its estimate puts the ground from the first pose, standing in the
// take-off zone, and judges a sighting's height above that ground: the GNSS height's bias
// moves the whole estimate by a metre or more, as much as the margin below the lowest balloon.

#include <gtest/gtest.h>

#include "mission_test_support.hpp"

namespace talon::nodes::test {
namespace {

class GroundReference : public MissionContextTest {
 protected:
  /// Starts the mission standing on its gear at home, the estimate's height off by
  /// height_error_m, then hovers 2.5 m up (as estimated) looking east.
  void StartOnTheGround(double height_error_m) {
    const MissionSetup setup;
    pose_ = LevelPose(
        setup.p_W_home + Eigen::Vector3d(0.0, 0.0, setup.takeoff_height_m + height_error_m), 0.0,
        0.0);
    UseSetup(setup);
    SetPose(Eigen::Vector3d(10.0, 20.0, 2.5), 0.0, 1.0);
  }

  /// The number of beliefs after one frame that holds a balloon at p_WT.
  std::size_t BeliefsAfterSeeing(const Eigen::Vector3d& p_WT) {
    Frame({Seen(p_WT, 1)});
    return context().world_model().balloons().size();
  }
};

TEST_F(GroundReference, IsTheFirstPoseLessTheTakeOffHeight) {
  StartOnTheGround(-1.2);
  const MissionSetup setup;
  EXPECT_NEAR(context().ground_z_W(), -1.2, 1e-12);
  EXPECT_DOUBLE_EQ(setup.takeoff_height_m, 0.3);
}

TEST_F(GroundReference, ABalloonSeenLowBecauseTheEstimateIsLowIsBelieved) {
  // Truly 2.2 m up, it is estimated at 1.0 m: 1.2 m of GNSS bias, below the 1.5 m gate.
  StartOnTheGround(-1.2);
  EXPECT_EQ(BeliefsAfterSeeing(Eigen::Vector3d(18.0, 20.0, 1.0)), 1u);
}

TEST_F(GroundReference, AThingOnTheGroundStaysClutterWhenTheEstimateIsHigh) {
  // A ball 0.5 m up, estimated at 1.7 m with 1.2 m of bias the other way: still clutter.
  StartOnTheGround(1.2);
  EXPECT_EQ(BeliefsAfterSeeing(Eigen::Vector3d(18.0, 20.0, 1.7)), 0u);
}

TEST_F(GroundReference, WithoutBiasTheGateIsTheRulesHeight) {
  StartOnTheGround(0.0);
  EXPECT_EQ(BeliefsAfterSeeing(Eigen::Vector3d(18.0, 20.0, 1.4)), 0u);
  EXPECT_EQ(BeliefsAfterSeeing(Eigen::Vector3d(18.0, 20.0, 1.6)), 1u);
}

TEST_F(GroundReference, AMissionStartedInTheAirTakesTheGroundAtHome) {
  // The fixture's first pose hovers 3 m up: not standing at home, so no bias is measured.
  EXPECT_DOUBLE_EQ(context().ground_z_W(), MissionSetup{}.p_W_home.z());
  EXPECT_EQ(BeliefsAfterSeeing(Eigen::Vector3d(18.0, 20.0, 1.0)), 0u);
}

}  // namespace
}  // namespace talon::nodes::test
