#include "sim/camera_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/seeding.hpp"
#include "sim/world.hpp"
#include "test_scenarios.hpp"

namespace talon::sim {
namespace {

// A camera at p_WC looking along world +x, level, rolled by roll_rad about its axis.
Eigen::Isometry3d LookEast(const Eigen::Vector3d& p_WC, double roll_rad = 0.0) {
  Eigen::Matrix3d R_WC0;
  R_WC0.col(0) = -Eigen::Vector3d::UnitY();  // x right
  R_WC0.col(1) = -Eigen::Vector3d::UnitZ();  // y down
  R_WC0.col(2) = Eigen::Vector3d::UnitX();   // z forward
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WC0 * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ());
  X_WC.translation() = p_WC;
  return X_WC;
}

bool IsSky(const cv::Vec3b& bgr) {
  return bgr[0] > bgr[2] + 20;
}

// The first row, from the top, of column u that is not sky.
int HorizonRow(const cv::Mat& image, int u) {
  for (int v = 0; v < image.rows; ++v) {
    if (!IsSky(image.at<cv::Vec3b>(v, u))) return v;
  }
  return image.rows;
}

TEST(CameraRenderer, HorizonIsLevelThroughThePrincipalPointForALevelCamera) {
  ArenaSpec arena;
  CameraRenderer renderer(CameraSpec::Forward().Flawless(), arena, 1, MakeNoiseSource(1, "camera"));
  cv::Mat image;
  SceneView scene;
  scene.arena = arena;
  // Looking eastwards from just outside the arena's far end, so only sky and ground are in
  // view.
  renderer.Render(LookEast({101, 25, 5}), scene, -1, {}, 0.0, image);
  ASSERT_EQ(image.cols, 640);
  ASSERT_EQ(image.rows, 480);
  // the horizon is 5 m / 5 km = 1 mrad below the axis: within a pixel of cy = 239.5
  EXPECT_NEAR(HorizonRow(image, 100), 240, 1);
  EXPECT_NEAR(HorizonRow(image, 540), 240, 1);
  EXPECT_TRUE(IsSky(image.at<cv::Vec3b>(10, 320)));
  EXPECT_FALSE(IsSky(image.at<cv::Vec3b>(470, 320)));
}

TEST(CameraRenderer, HorizonFollowsTheCameraRoll) {
  ArenaSpec arena;
  CameraRenderer renderer(CameraSpec::Forward().Flawless(), arena, 1, MakeNoiseSource(1, "camera"));
  cv::Mat image;
  SceneView scene;
  scene.arena = arena;
  const double roll_rad = 0.3;
  renderer.Render(LookEast({101, 25, 5}, roll_rad), scene, -1, {}, 0.0, image);
  // across 400 columns the horizon climbs or falls by 400 tan(roll) pixels
  const int left = HorizonRow(image, 120);
  const int right = HorizonRow(image, 520);
  EXPECT_NEAR(std::abs(right - left), 400 * std::tan(roll_rad), 3.0);
}

TEST(CameraRenderer, BalloonIsDrawnWhereTheCameraModelProjectsIt) {
  ArenaSpec arena;
  CameraSpec spec = CameraSpec::Forward().Flawless();
  spec.distortion = CameraSpec::Forward().distortion;
  CameraRenderer renderer(spec, arena, 1, MakeNoiseSource(1, "camera"));
  SceneView scene;
  scene.arena = arena;
  // All light from the sky: the silhouette's every pixel is bright enough to count as red.
  scene.lighting.ambient = 1.0;
  SceneView::Balloon balloon;
  balloon.p_WT = Eigen::Vector3d(58, 21, 3.5);
  balloon.radius_m = 0.225;
  balloon.colour = Colour{200, 30, 30};
  balloon.p_W_base = Eigen::Vector3d(58, 21, 0);
  balloon.p_W_pole_top = Eigen::Vector3d(58, 21, 3.275);
  scene.balloons.push_back(balloon);
  const Eigen::Isometry3d X_WC = LookEast({50, 20, 3});
  cv::Mat image;
  renderer.Render(X_WC, scene, -1, {}, 0.0, image);
  const Eigen::Vector2d centre = *renderer.camera().ProjectToPixel(X_WC.inverse() * balloon.p_WT);
  const double distance_m = (balloon.p_WT - X_WC.translation()).norm();
  const double radius_px =
      renderer.camera().intrinsics().fx_px * std::tan(std::asin(balloon.radius_m / distance_m));
  auto is_red = [](const cv::Vec3b& bgr) { return bgr[2] > 80 && bgr[2] > 2 * bgr[1]; };
  const int u0 = static_cast<int>(std::lround(centre.x()));
  const int v0 = static_cast<int>(std::lround(centre.y()));
  EXPECT_TRUE(is_red(image.at<cv::Vec3b>(v0, u0)));
  // the red run through the centre row spans the silhouette's diameter
  int red = 0;
  for (int u = 0; u < image.cols; ++u)
    red += is_red(image.at<cv::Vec3b>(v0, u)) ? 1 : 0;
  EXPECT_NEAR(red, 2 * radius_px, 2.0);
  EXPECT_FALSE(is_red(image.at<cv::Vec3b>(v0, u0 + static_cast<int>(radius_px) + 3)));
}

TEST(WorldSensors, CamerasRunAtTheirRatesWithTimestampsAndPoses) {
  Scenario scenario = testing::HoveringUav({20, 20, 5});
  // Without latency or losses, so the schedule is exact.
  scenario.uavs[0].cameras = {CameraSpec::Forward().Flawless(),
                              CameraSpec::Manipulator().Flawless()};
  scenario.faults.camera_dropouts.push_back({0, "forward", 0.5, 0.2});
  World world(scenario);
  world.StepFor(1.0);
  const std::vector<CameraFrame> frames = world.TakeCameraFrames(0);
  int forward = 0, manipulator = 0;
  for (const CameraFrame& f : frames) {
    (f.camera_name == "forward" ? forward : manipulator)++;
    EXPECT_FALSE(f.time_s >= 0.5 && f.time_s < 0.7 && f.camera_name == "forward");
    // the mission's pose is the estimate: near the truth, not equal to it
    EXPECT_LT((f.X_WC.translation() - f.X_WC_true.translation()).norm(), 5.0);
  }
  // frames 0 .. 1 s at 30 Hz is 31 frames, 6 lost to the drop-out, 8 kept in the queue
  EXPECT_EQ(static_cast<int>(frames.size()), World::kMaxQueuedFrames);
  world.StepFor(0.1);
  // (1.0, 1.1] s holds forward frames 31, 32, 33 (k / 30 s) and manipulator frame 16 (k / 15 s)
  EXPECT_EQ(world.TakeCameraFrames(0).size(), 3u + 1u);
  EXPECT_GT(forward + manipulator, 0);
  // and the camera model is the one the frames were rendered with
  EXPECT_EQ(world.camera_model(0, 1).intrinsics().width_px, 320);
  EXPECT_TRUE(world.camera_model(0, 0).intrinsics().distortion.IsZero());
  EXPECT_NEAR(world.camera_model(0, 0).intrinsics().HorizontalFov_rad(), M_PI / 2, 1e-12);
}

TEST(WorldSensors, DepthCameraDeliversRegisteredImagesAfterItsLatency) {
  Scenario scenario = testing::HoveringUav({20, 20, 3});
  scenario.uavs[0].cameras = {CameraSpec::Forward()};
  scenario.uavs[0].depth.enabled = true;
  BalloonSpec b;
  b.id = 0;
  b.p_W_base = {26.0, 20.0};  // 6 m ahead
  b.height_m = 3.0;
  scenario.balloons.push_back(b);
  World world(scenario);
  const DepthCameraSpec& spec = scenario.uavs[0].depth;
  const double step_s = world.step_s();
  int delivered = 0;
  while (world.time_s() < 1.0) {
    world.Step();
    for (const DepthFrame& frame : world.TakeDepthFrames(0)) {
      ++delivered;
      // Stamped with its exposure (the step at k / 15 Hz), handed over the latency later.
      const double k = std::round(frame.time_s * spec.rate_hz);
      EXPECT_NEAR(frame.time_s, k / spec.rate_hz, step_s);
      EXPECT_GE(world.time_s() + 0.5 * step_s, frame.time_s + spec.latency_s);
      EXPECT_LT(world.time_s() - step_s, frame.time_s + spec.latency_s);
      ASSERT_EQ(frame.depth_m.type(), CV_32FC1);
      EXPECT_EQ(frame.depth_m.cols, 212);
      EXPECT_EQ(frame.depth_m.rows, 120);
      // Registered to the forward camera: its optical centre and axes.
      const Eigen::Isometry3d X_WC = scenario.uavs[0].cameras[0].X_WC(world.multirotor(0).X_WB());
      EXPECT_LT((frame.X_WC_true.translation() - X_WC.translation()).norm(), 0.05);
      // The balloon's near surface on its centre pixel, within 4 sigma of the stereo noise.
      const Eigen::Vector3d p_CT = frame.X_WC_true.inverse() * world.balloon(0).p_WT();
      const auto pixel = world.depth_camera_model(0).ProjectToPixel(p_CT);
      ASSERT_TRUE(pixel.has_value());
      const float z = frame.depth_m.at<float>(static_cast<int>(std::lround(pixel->y())),
                                              static_cast<int>(std::lround(pixel->x())));
      const double truth_m = (p_CT.norm() - 0.225) * p_CT.normalized().z();
      if (z != 0.0f) {
        EXPECT_NEAR(z, truth_m, 4.0 * spec.NoiseStd_m(truth_m) + 0.02);
      }
    }
  }
  // Exposures at 0, 1/15, ..., 14/15 s; the last arrives at about 0.964 s.
  EXPECT_EQ(delivered, 15);
}

}  // namespace
}  // namespace talon::sim
