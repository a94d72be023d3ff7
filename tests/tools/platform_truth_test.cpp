// Nothing that crosses nodes::Platform is computed from the simulator's truth. Two kinds of
// check: (1) each datum equals what the vehicle's own sensors and estimator produced, and
// differs from the truth; (2) counterfactuals: two worlds that differ only in truth the
// vehicle cannot sense (balloons behind the camera: their colour, how many there are) hand
// the mission byte-identical data. An oracle reading (a range per balloon, a colour read off
// the scenario, a true pose) breaks (2) or (1).
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "sim/scenario_loader.hpp"
#include "tools/mission/mission_setup_from_scenario.hpp"
#include "tools/mission/sim_platform.hpp"

namespace talon::tools {
namespace {

sim::Scenario Fixture() {
  return sim::LoadScenario(std::string(TALON_TOOLS_TEST_DATA) + "/run/one_balloon.xml");
}

// The fixture with its UAV hovering at 4 m facing east and `count` balloons of `colour`
// behind it (west of the take-off spot, outside every camera's field of view).
sim::Scenario BalloonsBehind(int count, const sim::Colour& colour) {
  sim::Scenario scenario = Fixture();
  scenario.uavs[0].p_WB = Eigen::Vector3d(30.0, 20.0, 4.0);
  scenario.uavs[0].yaw_rad = 0.0;
  scenario.balloons.clear();
  for (int k = 0; k < count; ++k) {
    sim::BalloonSpec balloon;
    balloon.id = k;
    balloon.p_W_base = Eigen::Vector2d(12.0 - 2.0 * k, 14.0 + 3.0 * k);
    balloon.height_m = 3.0;
    balloon.colour = colour;
    scenario.balloons.push_back(balloon);
  }
  return scenario;
}

// Everything the mission is handed over `duration_s`, as one byte string: poses (every
// field), image times, poses and pixels, health.
std::string EverythingCrossing(const sim::Scenario& scenario, double duration_s) {
  sim::World world(scenario);
  SimPlatform platform(world, 0);
  std::string bytes;
  const auto put = [&bytes](const void* data, std::size_t size) {
    bytes.append(static_cast<const char*>(data), size);
  };
  const auto put_pose = [&](const Eigen::Isometry3d& X) { put(X.matrix().data(), 16 * 8); };
  while (world.time_s() < duration_s) {
    world.Step();
    const nodes::PoseEstimate pose = platform.pose();
    put(&pose.time_s, 8);
    put(pose.p_WB.data(), 24);
    put(pose.v_WB.data(), 24);
    put(pose.q_WB.coeffs().data(), 32);
    put(pose.w_WB_B.data(), 24);
    for (const nodes::CameraImage& image : platform.TakeCameraImages()) {
      put(&image.time_s, 8);
      put_pose(image.X_WC);
      put(image.image_bgr.data, image.image_bgr.total() * image.image_bgr.elemSize());
    }
    const nodes::PlatformHealth health = platform.health();
    put(&health, sizeof health);
  }
  return bytes;
}

TEST(PlatformTruth, CounterfactualsTheVehicleCannotSenseChangeNothingItIsHanded) {
  // Given balloons behind a hovering UAV: green ones, red ones, and three more of them.
  const std::string green = EverythingCrossing(BalloonsBehind(2, {30, 160, 60}), 1.5);
  const std::string red = EverythingCrossing(BalloonsBehind(2, {200, 30, 30}), 1.5);
  const std::string more = EverythingCrossing(BalloonsBehind(5, {30, 160, 60}), 1.5);
  // Then the mission is handed exactly the same bytes: nothing it gets reads their truth.
  ASSERT_GT(green.size(), 1000000u) << "images must have crossed";
  EXPECT_TRUE(green == red) << "a balloon's colour crossed the Platform";
  EXPECT_TRUE(green == more) << "the number of balloons crossed the Platform";
}

TEST(PlatformTruth, TheCounterfactualCheckCanFail) {
  // The same comparison sees a balloon the camera does see: it is not vacuous.
  sim::Scenario in_view = BalloonsBehind(2, {30, 160, 60});
  in_view.balloons[1].p_W_base = Eigen::Vector2d(38.0, 20.0);
  EXPECT_FALSE(EverythingCrossing(BalloonsBehind(2, {30, 160, 60}), 1.5) ==
               EverythingCrossing(in_view, 1.5));
}

TEST(PlatformTruth, PoseAndImagePosesAreTheEstimateAtTheirInstantNotTheTruth) {
  // Given a GNSS ten times worse than the fixture's, so estimate and truth are far apart.
  sim::Scenario scenario = Fixture();
  scenario.faults.gnss_degradations.push_back({0, 0.0, 10.0});
  sim::World world(scenario);
  SimPlatform platform(world, 0);
  world.StepFor(2.0);
  const nodes::PoseEstimate pose = platform.pose();
  EXPECT_EQ(pose.p_WB, world.estimated_state(0).p_WB);
  EXPECT_GT((pose.p_WB - world.true_state(0).p_WB).norm(), 0.3);
  EXPECT_LT(pose.time_s, world.time_s());
  const std::vector<nodes::CameraImage> images = platform.TakeCameraImages();
  ASSERT_FALSE(images.empty());
  const sim::CameraSpec& forward = scenario.uavs[0].cameras[0];
  for (const nodes::CameraImage& image : images) {
    const sim::EstimatedState at = world.navigation(0).EstimateAt(image.time_s);
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.linear() = at.q_WB.toRotationMatrix();
    X_WB.translation() = at.p_WB;
    EXPECT_TRUE(image.X_WC.isApprox(forward.X_WC(X_WB), 1e-12));
    EXPECT_GT(
        (image.X_WC.translation() - forward.X_WC(world.multirotor(0).X_WB()).translation()).norm(),
        0.3);
  }
}

TEST(PlatformTruth, TheMissionSetupCarriesNoBalloonTruth) {
  // Two scenarios that differ in every balloon fact give one setup: count comes from the
  // mission configuration, and nothing else of the balloons is read.
  const nodes::MissionSetup a = MissionSetupFor(BalloonsBehind(2, {30, 160, 60}), 0, 5);
  const nodes::MissionSetup b = MissionSetupFor(BalloonsBehind(5, {200, 30, 30}), 0, 5);
  EXPECT_EQ(a.balloons_expected, 5);
  EXPECT_EQ(b.balloons_expected, 5);
  EXPECT_EQ(a.p_W_home, b.p_W_home);
  EXPECT_EQ(a.time_limit_s, b.time_limit_s);
  EXPECT_EQ(a.arena.corners_W().size(), b.arena.corners_W().size());
}

}  // namespace
}  // namespace talon::tools
