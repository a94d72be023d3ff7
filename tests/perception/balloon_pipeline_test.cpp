#include "perception/pipeline/balloon_pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "perception/pipeline/detect_and_localise.hpp"
#include "sphere_scene.hpp"

namespace talon::perception {
namespace {

using testing::Background;
using testing::kGreenBgr;
using testing::kRedBgr;
using testing::kWhiteBgr;
using testing::RenderScene;
using testing::SceneBalloon;
using testing::SceneOptions;

constexpr double kPi = std::numbers::pi;

// Camera at p_WC looking along world +x, pitched down by pitch_rad.
Eigen::Isometry3d LookingAlongX(const Eigen::Vector3d& p_WC, double pitch_rad) {
  Eigen::Matrix3d R_WC_level;
  R_WC_level.col(0) = Eigen::Vector3d(0, -1, 0);  // C x right = W -y
  R_WC_level.col(1) = Eigen::Vector3d(0, 0, -1);  // C y down = W -z
  R_WC_level.col(2) = Eigen::Vector3d(1, 0, 0);   // C z forward = W x
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  // Pitch down: rotate about C's x axis so that forward tilts toward -z in W.
  X_WC.linear() = R_WC_level * Eigen::AngleAxisd(-pitch_rad, Eigen::Vector3d::UnitX());
  X_WC.translation() = p_WC;
  return X_WC;
}

TEST(DetectorContext, HorizonRowFollowsCameraPitch) {
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2));
  const auto level = DetectorContext::FromCameraAttitude(
      camera, LookingAlongX(Eigen::Vector3d::Zero(), 0).linear());
  EXPECT_NEAR(level.horizon_row_px, 239.5, 1e-9);
  // Pitched down by 10 degrees, the horizon rises by f tan(10 deg).
  const auto down = DetectorContext::FromCameraAttitude(
      camera, LookingAlongX(Eigen::Vector3d::Zero(), 10 * kPi / 180).linear());
  EXPECT_NEAR(down.horizon_row_px, 239.5 - 320 * std::tan(10 * kPi / 180), 1e-9);
  const auto nadir = DetectorContext::FromCameraAttitude(
      camera, LookingAlongX(Eigen::Vector3d::Zero(), kPi / 2).linear());
  EXPECT_TRUE(std::isnan(nadir.horizon_row_px));
}

TEST(BalloonPipeline, LocalisesTracksAndOrdersBalloonsInTheWorld) {
  // given three balloons of three colours ahead of a camera 3 m up, pitched down 5 degrees
  const CameraIntrinsics intrinsics = CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2);
  const PinholeCamera camera(intrinsics);
  const Eigen::Isometry3d X_WC = LookingAlongX({0, 0, 3}, 5 * kPi / 180);
  const std::vector<Eigen::Vector3d> p_WT = {{12, 2, 3.5}, {6, -1, 2.5}, {9, 0.5, 4.0}};
  const std::vector<cv::Vec3d> colours = {kRedBgr, kGreenBgr, kWhiteBgr};
  std::vector<SceneBalloon> scene;
  for (std::size_t i = 0; i < p_WT.size(); ++i) {
    scene.push_back({X_WC.inverse() * p_WT[i], 0.225, colours[i]});
  }
  SceneOptions options;
  options.background = Background::kHorizon;
  options.horizon_row_px =
      DetectorContext::FromCameraAttitude(camera, X_WC.linear()).horizon_row_px;
  BalloonPipeline pipeline(intrinsics, BalloonPipelineParams{});
  std::vector<std::int64_t> first_ids;
  for (int frame = 0; frame < 4; ++frame) {
    options.seed = frame + 1;
    // when four frames are processed
    const auto& estimates = pipeline.Process(RenderScene(camera, scene, options), 0.1, X_WC);
    ASSERT_EQ(estimates.size(), 3u) << "frame " << frame;
    // then the balloons are nearest first, where they are in the world, with stable ids
    EXPECT_EQ(estimates[0].class_id, 1);
    EXPECT_EQ(estimates[1].class_id, 2);
    EXPECT_EQ(estimates[2].class_id, 0);
    for (const auto& estimate : estimates) {
      const Eigen::Vector3d& truth = p_WT[estimate.class_id];
      EXPECT_LE((estimate.p_WT - truth).norm(), 0.03 * (truth - X_WC.translation()).norm());
      EXPECT_EQ(estimate.confirmed, frame >= 2);
    }
    std::vector<std::int64_t> ids;
    for (const auto& estimate : estimates)
      ids.push_back(estimate.track_id);
    if (frame == 0) first_ids = ids;
    EXPECT_EQ(ids, first_ids);
  }
}

TEST(BalloonPipeline, FusesADepthImageOfItsOwnResolutionWithADistortedColourCamera) {
  // The colour camera has barrel distortion; the depth image is an ideal 212 x 120 pinhole of
  // 87 x 58 degrees registered to it. The balloon's colour pixels go through the colour
  // model's undistortion, its depth through the depth intrinsics.
  CameraIntrinsics intrinsics = CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2);
  intrinsics.distortion.k1 = -0.12;
  intrinsics.distortion.k2 = 0.02;
  const PinholeCamera camera(intrinsics);
  const Eigen::Isometry3d X_WC = LookingAlongX({0, 0, 3}, 0);
  const Eigen::Vector3d p_CT(2.2, -0.9, 6.0);
  SceneOptions options;
  const cv::Mat image = RenderScene(camera, {{p_CT, 0.225, kRedBgr}}, options);
  RegisteredDepth depth;
  depth.intrinsics = testing::D435Depth();
  depth.depth_m = testing::SphereDepthImage(depth.intrinsics, p_CT, 0.225, 9.0, 0.7);
  depth.X_WC = X_WC;
  BalloonPipeline pipeline(intrinsics, BalloonPipelineParams{});
  const auto& estimates = pipeline.Process(image, 0.1, X_WC, &depth);
  ASSERT_EQ(estimates.size(), 1u);
  EXPECT_TRUE(estimates[0].depth_fused);
  EXPECT_LE(std::abs(estimates[0].range_m - p_CT.norm()), 0.05);
  EXPECT_LT(estimates[0].range_sigma_m, 0.2);
  // Without the depth image the same frame is localised from the balloon's size alone.
  BalloonPipeline vision_only(intrinsics, BalloonPipelineParams{});
  EXPECT_FALSE(vision_only.Process(image, 0.1, X_WC).at(0).depth_fused);
}

TEST(BalloonPipeline, RejectsImagesOfTheWrongSize) {
  BalloonPipeline pipeline(CameraIntrinsics::FromHorizontalFov(640, 480, 1.5),
                           BalloonPipelineParams{});
  EXPECT_THROW(pipeline.Process(cv::Mat(10, 10, CV_8UC3), 0.1, Eigen::Isometry3d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(BalloonPipeline(CameraIntrinsics::FromHorizontalFov(640, 480, 1.5),
                               BalloonPipelineParams{}, nullptr),
               std::invalid_argument);
}

// A detector that reports fixed boxes without outlines, as a DNN does.
class FixedBoxDetector final : public Detector {
 public:
  explicit FixedBoxDetector(std::vector<Detection> detections)
      : detections_(std::move(detections)) {}
  using Detector::Detect;
  std::vector<Detection> Detect(const cv::Mat&, const DetectorContext&) override {
    return detections_;
  }

 private:
  std::vector<Detection> detections_;
};

TEST(DetectAndLocalise, LocalisesBoxOnlyDetectionsAndOrdersNearestFirst) {
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2));
  const std::vector<Eigen::Vector3d> p_CT = {{1.0, 0.2, 11.0}, {-1.5, 0.3, 5.0}};
  SceneOptions options;
  const cv::Mat image =
      RenderScene(camera, {{p_CT[0], 0.225, kRedBgr}, {p_CT[1], 0.225, kGreenBgr}}, options);
  std::vector<Detection> boxes(3);
  boxes[0].box_px = testing::TrueSphereBox(camera, p_CT[0], 0.225);
  boxes[0].class_id = 0;
  boxes[1].box_px = testing::TrueSphereBox(camera, p_CT[1], 0.225);
  boxes[1].class_id = 1;
  boxes[2].box_px = cv::Rect2d(10, 10, 20, 20);  // nothing red there
  boxes[2].class_id = 0;
  FixedBoxDetector detector(boxes);
  const ColourSegmenter segmenter(
      {ColourClassSpec::Preset("red"), ColourClassSpec::Preset("green")});
  const BalloonLocaliser localiser(camera, {});
  const auto results = DetectAndLocalise(image, detector, localiser, segmenter);
  ASSERT_EQ(results.size(), 3u);
  ASSERT_TRUE(results[0].estimate && results[1].estimate);
  EXPECT_EQ(results[0].detection.class_id, 1);
  EXPECT_LE((results[0].estimate->p_CT - p_CT[1]).norm(), 0.03 * p_CT[1].norm());
  EXPECT_LE((results[1].estimate->p_CT - p_CT[0]).norm(), 0.03 * p_CT[0].norm());
  EXPECT_FALSE(results[2].estimate.has_value());
}

// Wraps a detector and drops its output on chosen frames, as a detector that misses does.
class DroppingDetector final : public Detector {
 public:
  DroppingDetector(std::unique_ptr<Detector> inner, std::vector<int> drop_frames)
      : inner_(std::move(inner)), drop_frames_(std::move(drop_frames)) {}
  using Detector::Detect;
  std::vector<Detection> Detect(const cv::Mat& image, const DetectorContext& context) override {
    auto detections = inner_->Detect(image, context);
    const bool drop =
        std::find(drop_frames_.begin(), drop_frames_.end(), frame_++) != drop_frames_.end();
    return drop ? std::vector<Detection>{} : detections;
  }

 private:
  std::unique_ptr<Detector> inner_;
  std::vector<int> drop_frames_;
  int frame_ = 0;
};

TEST(BalloonPipeline, LocalisesACoastingTrackBySegmentingItsPredictedBox) {
  const CameraIntrinsics intrinsics = CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2);
  const PinholeCamera camera(intrinsics);
  const Eigen::Isometry3d X_WC = LookingAlongX(Eigen::Vector3d::Zero(), 0);
  BalloonPipelineParams params;
  auto inner = std::make_unique<ColourAndShapeDetector>(params.detector);
  BalloonPipeline pipeline(intrinsics, params,
                           std::make_unique<DroppingDetector>(std::move(inner), std::vector{3}));
  for (int frame = 0; frame < 5; ++frame) {
    const Eigen::Vector3d p_CT(-1.0 + 0.05 * frame, 0.1, 8.0);
    SceneOptions options;
    options.seed = frame + 1;
    const auto& estimates =
        pipeline.Process(RenderScene(camera, {{p_CT, 0.225, kRedBgr}}, options), 0.1, X_WC);
    ASSERT_EQ(estimates.size(), 1u) << "frame " << frame;
    EXPECT_EQ(estimates[0].track_id, 1);
    EXPECT_LE((estimates[0].p_CT - p_CT).norm(), 0.03 * p_CT.norm()) << "frame " << frame;
    if (frame == 3) {
      EXPECT_EQ(pipeline.tracker().tracks()[0].detection_index, -1);  // it really coasted
    }
  }
}

}  // namespace
}  // namespace talon::perception
