// SimPlatform: nodes::Platform on a simulated UAV. What the mission sees is the estimate and
// the forward camera; what it sends reaches the autopilot.
#include "tools/mission/sim_platform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "sim/scenario_loader.hpp"

namespace talon::tools {
namespace {

sim::Scenario Fixture() {
  return sim::LoadScenario(std::string(TALON_TOOLS_TEST_DATA) + "/run/one_balloon.xml");
}

TEST(SimPlatform, DescribesTheForwardCameraAndTheSpikeTipFromTheScenario) {
  const sim::Scenario scenario = Fixture();
  sim::World world(scenario);
  const SimPlatform platform(world, 0);
  const sim::UavSpec& uav = scenario.uavs[0];
  EXPECT_EQ(platform.description().name, uav.name);
  EXPECT_EQ(platform.description().forward_camera.width_px, uav.cameras[0].width_px);
  EXPECT_TRUE(platform.description().p_BC.isApprox(uav.cameras[0].p_BC));
  // Spike tip = base + length along body x: 0.75 + 1.0 m for the default airframe.
  EXPECT_NEAR(platform.description().p_BS.x(),
              uav.multirotor.spike_base_B.x() + uav.multirotor.spike_length_m, 1e-12);
}

TEST(SimPlatform, PoseIsTheEstimateNotTheTruth) {
  const sim::Scenario scenario = Fixture();
  sim::World world(scenario);
  const SimPlatform platform(world, 0);
  world.StepFor(1.0);
  const nodes::PoseEstimate pose = platform.pose();
  EXPECT_EQ(pose.p_WB, world.estimated_state(0).p_WB);
  // Stamped with the instant it describes: the newest published, latency_s before now.
  EXPECT_DOUBLE_EQ(pose.time_s, world.estimated_state(0).time_s);
  EXPECT_LE(pose.time_s, world.time_s() - scenario.uavs[0].estimator.latency_s + 1e-9);
  // GNSS noise and bias: the estimate is off the truth (by decimetres), never equal to it.
  EXPECT_GT((pose.p_WB - world.true_state(0).p_WB).norm(), 1e-4);
}

TEST(SimPlatform, ImagesAreTheForwardCameraWithTheirTimeAndRangesCarryNoTruth) {
  const sim::Scenario scenario = Fixture();
  sim::World world(scenario);
  SimPlatform platform(world, 0);
  world.StepFor(0.2);  // 30 Hz forward, 15 Hz manipulator: both have rendered by now
  const std::vector<nodes::CameraImage> images = platform.TakeCameraImages();
  ASSERT_FALSE(images.empty());
  for (const nodes::CameraImage& image : images) {
    EXPECT_EQ(image.image_bgr.cols, scenario.uavs[0].cameras[0].width_px);
    EXPECT_EQ(image.image_bgr.rows, scenario.uavs[0].cameras[0].height_px);
    EXPECT_LE(image.time_s, world.time_s());
  }
  EXPECT_TRUE(platform.TakeCameraImages().empty()) << "taken images are gone";
  EXPECT_TRUE(platform.health().camera_ok);
  EXPECT_TRUE(platform.health().flying_ok);
}

TEST(SimPlatform, DepthImagesCarryTheEstimatedCameraPoseAtTheirExposure) {
  const sim::Scenario scenario = Fixture();
  sim::World world(scenario);
  SimPlatform platform(world, 0);
  const sim::CameraSpec& forward = scenario.uavs[0].cameras[0];
  const auto pose = [](const Eigen::Quaterniond& q_WB, const Eigen::Vector3d& p_WB) {
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.linear() = q_WB.toRotationMatrix();
    X_WB.translation() = p_WB;
    return X_WB;
  };
  // The estimated (the filter's estimate for that instant) and the true camera pose after
  // every step: a frame exposed in a step carries the estimate of its exposure's instant.
  std::vector<std::pair<double, Eigen::Isometry3d>> estimated, truth;
  std::vector<nodes::DepthImage> images;
  while (world.time_s() < 1.0) {
    world.Step();
    const sim::EstimatedState e = world.navigation(0).EstimateAt(world.time_s());
    estimated.emplace_back(world.time_s(), forward.X_WC(pose(e.q_WB, e.p_WB)));
    truth.emplace_back(world.time_s(), forward.X_WC(world.multirotor(0).X_WB()));
    for (nodes::DepthImage& image : platform.TakeDepthImages())
      images.push_back(image);
  }
  ASSERT_GE(images.size(), 10u);
  for (const nodes::DepthImage& image : images) {
    const auto at = [&](const std::vector<std::pair<double, Eigen::Isometry3d>>& poses) {
      for (const auto& [t, X] : poses) {
        if (std::abs(t - image.time_s) < 1e-9) return X;
      }
      ADD_FAILURE() << "no step at " << image.time_s;
      return Eigen::Isometry3d::Identity();
    };
    EXPECT_TRUE(image.X_WC.isApprox(at(estimated), 1e-12)) << "at " << image.time_s;
    // GNSS error: decimetres from the pose the image was rendered from.
    EXPECT_GT((image.X_WC.translation() - at(truth).translation()).norm(), 1e-4);
    EXPECT_EQ(image.intrinsics.width_px, image.depth_m.cols);
    EXPECT_EQ(image.intrinsics.height_px, image.depth_m.rows);
  }
}

TEST(SimPlatform, AClimbCommandReachesTheAutopilot) {
  const sim::Scenario scenario = Fixture();
  sim::World world(scenario);
  SimPlatform platform(world, 0);
  const double z0_m = world.true_state(0).p_WB.z();
  control::VelocityCommand climb;
  climb.v_WB = Eigen::Vector3d(0.0, 0.0, 1.0);
  platform.Send(climb);
  world.StepFor(3.0);
  // Accelerating at most 2 m/s^2 to 1 m/s, then holding it: at least a metre in 3 s.
  EXPECT_GT(world.true_state(0).p_WB.z() - z0_m, 1.0);
  EXPECT_LT(world.true_state(0).p_WB.z() - z0_m, 3.0);
}

}  // namespace
}  // namespace talon::tools
