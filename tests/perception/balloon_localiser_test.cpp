#include "perception/localisation/balloon_localiser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "perception/detection/colour_and_shape_detector.hpp"
#include "perception/localisation/sphere_cone_fit.hpp"
#include "sphere_scene.hpp"

namespace talon::perception {
namespace {

using testing::Background;
using testing::kRedBgr;
using testing::kWhiteBgr;
using testing::PointOffAxis;
using testing::RenderScene;
using testing::SceneOptions;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRadius_m = 0.225;

PinholeCamera Camera640() {
  return PinholeCamera(CameraIntrinsics::FromHorizontalFov(640, 480, 90 * kDeg));
}

// Renders one balloon, detects it, localises its outline; nullopt if any stage fails.
std::optional<BalloonEstimate> RenderAndLocalise(const PinholeCamera& camera,
                                                 const Eigen::Vector3d& p_CT,
                                                 const cv::Vec3d& colour_bgr, Background background,
                                                 std::uint64_t seed) {
  SceneOptions options;
  options.background = background;
  options.seed = seed;
  const cv::Mat image = RenderScene(camera, {{p_CT, kRadius_m, colour_bgr}}, options);
  ColourAndShapeDetector detector(
      ColourAndShapeDetectorParams::ForColours({"red", "green", "white"}));
  const auto detections = detector.Detect(image);
  if (detections.size() != 1) return std::nullopt;
  const BalloonLocaliser localiser(camera, {});
  return localiser.LocaliseOutline(detections[0].outline_px);
}

TEST(FitSphereCone, RecoversExactConeFromSilhouetteRays) {
  const Eigen::Vector3d p_CT(3.0, -2.0, 6.0);
  const double half_angle = std::asin(kRadius_m / p_CT.norm());
  const Eigen::Vector3d axis = p_CT.normalized();
  const Eigen::Vector3d e1 = axis.cross(Eigen::Vector3d::UnitX()).normalized();
  const Eigen::Vector3d e2 = axis.cross(e1);
  std::vector<Eigen::Vector3d> rays;
  for (int i = 0; i < 40; ++i) {
    const double t = 2 * std::numbers::pi * i / 40;
    rays.push_back((std::cos(half_angle) * axis +
                    std::sin(half_angle) * (std::cos(t) * e1 + std::sin(t) * e2)));
  }
  const auto cone = FitSphereCone(rays);
  ASSERT_TRUE(cone.has_value());
  EXPECT_NEAR(cone->half_angle_rad, half_angle, 1e-10);
  EXPECT_LT((cone->axis_C - axis).norm(), 1e-10);
  EXPECT_LT(cone->residual_rad, 1e-10);
  EXPECT_FALSE(FitSphereCone({axis, axis}).has_value());
}

TEST(BalloonLocaliser, RangeErrorAtMostThreePercentAtTenMetres) {
  const PinholeCamera camera = Camera640();
  for (double off_axis_deg : {0.0, 15.0, 30.0}) {
    for (Background background : {Background::kSky, Background::kGround}) {
      for (int trial = 0; trial < 6; ++trial) {
        // given a balloon 10 m away at a sub-pixel position that varies per trial
        const Eigen::Vector3d p_CT =
            PointOffAxis(10.0 + 0.011 * trial, off_axis_deg * kDeg, 0.4 + 0.013 * trial);
        const auto estimate = RenderAndLocalise(camera, p_CT, kRedBgr, background, trial + 1);
        ASSERT_TRUE(estimate.has_value());
        // then the range is within 3 % and the position within 3 % of range
        EXPECT_LE(std::abs(estimate->range_m / p_CT.norm() - 1.0), 0.03)
            << off_axis_deg << " deg, trial " << trial;
        EXPECT_LE((estimate->p_CT - p_CT).norm(), 0.03 * p_CT.norm());
        EXPECT_GT(estimate->range_sigma_m, 0.0);
      }
    }
  }
}

TEST(BalloonLocaliser, BiasAtMostTwoPercentAtFortyFiveDegreesOffAxis) {
  const PinholeCamera camera = Camera640();
  for (double range_m : {5.0, 10.0, 15.0}) {
    double sum_ratio = 0.0;
    double sum_naive_ratio = 0.0;
    const int trials = 8;
    for (int trial = 0; trial < trials; ++trial) {
      // 45 degrees toward the image corner, which a 90 degree, 4:3 camera still sees
      const Eigen::Vector3d p_CT =
          PointOffAxis(range_m + 0.017 * trial, 45 * kDeg, std::atan2(3.0, 4.0) + 0.004 * trial);
      const auto estimate =
          RenderAndLocalise(camera, p_CT, kWhiteBgr, Background::kGround, 100 + trial);
      ASSERT_TRUE(estimate.has_value()) << range_m << " m trial " << trial;
      sum_ratio += estimate->range_m / p_CT.norm();
      // The naive estimate: the box's larger side as the diameter, on-axis formula.
      const double size_px = std::max(estimate->box_px.width, estimate->box_px.height);
      sum_naive_ratio += (2 * kRadius_m * camera.intrinsics().fx_px / size_px) / p_CT.norm();
    }
    const double bias = sum_ratio / trials - 1.0;
    const double naive_bias = sum_naive_ratio / trials - 1.0;
    EXPECT_LE(std::abs(bias), 0.02) << range_m << " m";
    // and the correction matters: the naive fit is off by tens of percent here
    EXPECT_LT(naive_bias, -0.25) << range_m << " m";
  }
}

TEST(BalloonLocaliser, StaysAccurateThroughLensDistortion) {
  CameraIntrinsics intrinsics = CameraIntrinsics::FromHorizontalFov(640, 480, 90 * kDeg);
  intrinsics.distortion = {-0.25, 0.06, 0.0008, -0.0005, 0.0};
  const PinholeCamera camera(intrinsics);
  const Eigen::Vector3d p_CT = PointOffAxis(8.0, 30 * kDeg, 2.5);
  const auto estimate = RenderAndLocalise(camera, p_CT, kRedBgr, Background::kSky, 3);
  ASSERT_TRUE(estimate.has_value());
  EXPECT_LE((estimate->p_CT - p_CT).norm(), 0.03 * p_CT.norm());
}

TEST(BalloonLocaliser, LocalisesFromABoxAlone) {
  const PinholeCamera camera = Camera640();
  const Eigen::Vector3d p_CT = PointOffAxis(6.0, 20 * kDeg, 1.0);
  SceneOptions options;
  const cv::Mat image = RenderScene(camera, {{p_CT, kRadius_m, kRedBgr}}, options);
  const ColourSegmenter segmenter({ColourClassSpec::Preset("red")});
  const BalloonLocaliser localiser(camera, {});
  // A loose box, as a DNN or a coasting track would give.
  cv::Rect2d box = testing::TrueSphereBox(camera, p_CT, kRadius_m);
  box.x += 3;
  box.width += 4;
  const auto estimate = localiser.LocaliseInBox(image, box, 0, segmenter);
  ASSERT_TRUE(estimate.has_value());
  EXPECT_LE((estimate->p_CT - p_CT).norm(), 0.03 * p_CT.norm());
}

TEST(BalloonLocaliser, FusesDepthInRangeAndIgnoresItOutside) {
  const PinholeCamera camera = Camera640();
  const Eigen::Vector3d p_CT = PointOffAxis(9.0, 10 * kDeg, 0.0);
  const auto vision = RenderAndLocalise(camera, p_CT, kRedBgr, Background::kSky, 5);
  ASSERT_TRUE(vision.has_value());
  SceneOptions options;
  const cv::Mat image = RenderScene(camera, {{p_CT, kRadius_m, kRedBgr}}, options);
  ColourAndShapeDetector detector(ColourAndShapeDetectorParams::ForColours({"red"}));
  const auto outline = detector.Detect(image).at(0).outline_px;
  const BalloonLocaliser localiser(camera, {});
  // The true depth of the near surface on the centre ray: (L - R) * o_z.
  const Eigen::Vector3d o_CT = p_CT.normalized();
  DepthReading depth;
  depth.depth_m = (p_CT.norm() - kRadius_m) * o_CT.z();
  depth.sigma_m = 0.02;
  const auto fused = localiser.LocaliseOutline(outline, depth);
  ASSERT_TRUE(fused.has_value());
  EXPECT_TRUE(fused->depth_fused);
  EXPECT_LT(fused->range_sigma_m, vision->range_sigma_m);
  EXPECT_LE(std::abs(fused->range_m - p_CT.norm()), 0.05);
  DepthReading too_far;
  too_far.depth_m = 15.0;
  const auto ignored = localiser.LocaliseOutline(outline, too_far);
  ASSERT_TRUE(ignored.has_value());
  EXPECT_FALSE(ignored->depth_fused);
  EXPECT_DOUBLE_EQ(ignored->range_m, ignored->vision_range_m);
}

// A vision estimate of a balloon at p_CT whose size-based range is off by range_error.
BalloonEstimate VisionEstimate(const Eigen::Vector3d& p_CT, double range_error) {
  BalloonEstimate estimate;
  estimate.o_CT = p_CT.normalized();
  estimate.vision_range_m = p_CT.norm() * (1.0 + range_error);
  estimate.range_m = estimate.vision_range_m;
  estimate.p_CT = estimate.range_m * estimate.o_CT;
  return estimate;
}

TEST(BalloonLocaliser, SamplesTheBalloonsCoreInADepthImageOfAnotherResolution) {
  // A 640 x 480 colour camera and a 212 x 120 depth image of another field of view: the
  // balloon lies at other pixels in each. Its rim reads the background (9 m), as a pole or
  // the background may win there; only the core's median counts.
  const BalloonLocaliser localiser(Camera640(), {});
  const Eigen::Vector3d p_CT = PointOffAxis(5.0, 25 * kDeg, 0.6);
  RegisteredDepth depth;
  depth.intrinsics = testing::D435Depth();
  depth.depth_m = testing::SphereDepthImage(depth.intrinsics, p_CT, kRadius_m, 9.0, 0.7);
  const Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  depth.X_WC = X_WC;
  // The vision range 8 % long: the same centre, a core sized by the angle that range implies.
  const auto reading = localiser.SampleDepth(depth, X_WC, VisionEstimate(p_CT, 0.08));
  ASSERT_TRUE(reading.has_value());
  // The near surface on the centre ray, (L - R) o_z; the core's median lies a little deeper
  // (the surface recedes by R (1 - cos) across the core): within 2 cm.
  const double truth_m = (p_CT.norm() - kRadius_m) * p_CT.normalized().z();
  EXPECT_NEAR(reading->depth_m, truth_m, 0.02);
}

TEST(BalloonLocaliser, TakesTheCameraMotionBetweenTheTwoExposuresOut) {
  // The depth image was exposed from a pose 0.4 m to the right and turned 4 degrees: the
  // balloon sits elsewhere in it, and the reading comes back as the depth in C.
  const BalloonLocaliser localiser(Camera640(), {});
  const Eigen::Vector3d p_CT = PointOffAxis(6.0, 10 * kDeg, 2.0);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.translation() = Eigen::Vector3d(10, 20, 3);
  Eigen::Isometry3d X_CD = Eigen::Isometry3d::Identity();
  X_CD.translation() = Eigen::Vector3d(0.4, 0.0, 0.1);
  X_CD.linear() = Eigen::AngleAxisd(4 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
  RegisteredDepth depth;
  depth.intrinsics = testing::D435Depth();
  depth.X_WC = X_WC * X_CD;
  depth.depth_m =
      testing::SphereDepthImage(depth.intrinsics, X_CD.inverse() * p_CT, kRadius_m, 9.0, 0.7);
  const auto reading = localiser.SampleDepth(depth, X_WC, VisionEstimate(p_CT, -0.05));
  ASSERT_TRUE(reading.has_value());
  EXPECT_NEAR(reading->depth_m, (p_CT.norm() - kRadius_m) * p_CT.normalized().z(), 0.03);
}

// Found flying trees/fly_through.xml (seed 22): the spike passed through the target's spot,
// the camera came within the balloon's radius of it, and the core's half-width,
// tan(asin(min(1, R / range))), was 1e16 pixels: the loop over it never ended.
TEST(BalloonLocaliser, ASpotInsideTheBalloonsRadiusReadsNothingAndOneJustOutsideReadsTheImage) {
  const BalloonLocaliser localiser(Camera640(), {});
  // The depth camera 0.1 m behind the colour camera: the spot is further from it.
  Eigen::Isometry3d X_CD = Eigen::Isometry3d::Identity();
  X_CD.translation() = Eigen::Vector3d(0.0, 0.0, -0.1);
  RegisteredDepth depth;
  depth.intrinsics = testing::D435Depth();
  depth.X_WC = X_CD;
  depth.depth_m =
      cv::Mat(depth.intrinsics.height_px, depth.intrinsics.width_px, CV_32FC1, cv::Scalar(0.4f));
  const Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  EXPECT_FALSE(localiser.SampleDepth(depth, X_WC, VisionEstimate(Eigen::Vector3d(0, 0, 0.2), 0))
                   .has_value());
  EXPECT_FALSE(
      localiser.SampleDepth(depth, X_WC, VisionEstimate(Eigen::Vector3d(0, 0, kRadius_m), 0))
          .has_value());
  // A hair's breadth outside: a core of thousands of pixels across, the whole image in it.
  const auto reading = localiser.SampleDepth(
      depth, X_WC, VisionEstimate(Eigen::Vector3d(0, 0, kRadius_m * 1.0001), 0));
  ASSERT_TRUE(reading.has_value());
  // 0.4 m from the depth camera, which stands 0.1 m behind: 0.3 m from the colour camera.
  EXPECT_NEAR(reading->depth_m, 0.3, 1e-6);
}

TEST(BalloonLocaliser, ReadsACoreWithoutValidPixelsAsNothingWithinTheSpan) {
  const BalloonLocaliser localiser(Camera640(), {});
  const Eigen::Vector3d p_CT(0.5, 0.2, 4.0);
  RegisteredDepth depth;
  depth.intrinsics = testing::D435Depth();
  depth.depth_m = cv::Mat::zeros(120, 212, CV_32FC1);  // 0: invalid, RealSense's convention
  const auto nothing = localiser.SampleDepth(depth, depth.X_WC, VisionEstimate(p_CT, 0));
  ASSERT_TRUE(nothing.has_value());
  EXPECT_TRUE(std::isinf(nothing->depth_m));
  // Beyond max_depth_m (10 m) is not trusted either: a balloon at 11 m reads as nothing within
  // the span, one at 4 m before the same far background reads its depth.
  const Eigen::Vector3d p_CT_far = p_CT * (11.0 / p_CT.norm());
  depth.depth_m = testing::SphereDepthImage(depth.intrinsics, p_CT_far, kRadius_m, 20.0);
  const auto far = localiser.SampleDepth(depth, depth.X_WC, VisionEstimate(p_CT_far, 0));
  ASSERT_TRUE(far.has_value());
  EXPECT_TRUE(std::isinf(far->depth_m));
  depth.depth_m = testing::SphereDepthImage(depth.intrinsics, p_CT, kRadius_m, 20.0);
  const auto near = localiser.SampleDepth(depth, depth.X_WC, VisionEstimate(p_CT, 0));
  ASSERT_TRUE(near.has_value());
  EXPECT_TRUE(std::isfinite(near->depth_m));
  // An image of another size than its intrinsics is refused.
  depth.depth_m = cv::Mat(240, 320, CV_32FC1, cv::Scalar(4.0f));
  EXPECT_FALSE(localiser.SampleDepth(depth, depth.X_WC, VisionEstimate(p_CT, 0)).has_value());
}

TEST(BalloonLocaliser, NoDepthReadingForACoreMostlyOutsideTheDepthImage) {
  // The colour camera sees wider than the depth camera: a balloon near the colour image's
  // edge lies off the depth image, and its invalid pixels there say nothing.
  const BalloonLocaliser localiser(Camera640(), {});
  RegisteredDepth depth;
  depth.intrinsics = testing::D435Depth();
  depth.depth_m = cv::Mat::zeros(120, 212, CV_32FC1);
  const Eigen::Vector3d p_CT_low(0.0, 3.2, 4.0);  // 39 degrees down; the depth image spans 29
  EXPECT_FALSE(localiser.SampleDepth(depth, depth.X_WC, VisionEstimate(p_CT_low, 0)).has_value());
}

TEST(BalloonLocaliser, DepthFurtherThanTheSizeRefutesABalloon) {
  // Given a round thing whose size puts it at 6 m on the axis:
  const BalloonLocaliser localiser(Camera640(), {});
  const BalloonEstimate vision = VisionEstimate(Eigen::Vector3d(0.0, 0.0, 6.0), 0);
  DepthReading reading;
  // a reading that agrees (the near surface at 6 - R) refutes nothing, nor one nearer (a net);
  reading.depth_m = 6.0 - kRadius_m;
  EXPECT_FALSE(localiser.RefutedByDepth(reading, vision));
  reading.depth_m = 2.0;
  EXPECT_FALSE(localiser.RefutedByDepth(reading, vision));
  // one at 9 m (sigma 0.29 m) puts it at least 8.3 m off, more than 1.15 x 6 m: refuted;
  reading.depth_m = 9.0;
  EXPECT_TRUE(localiser.RefutedByDepth(reading, vision));
  // nothing within the span (a board 20 m off) refutes it too; no reading at all does not.
  reading.depth_m = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(localiser.RefutedByDepth(reading, vision));
  reading.depth_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(localiser.RefutedByDepth(reading, vision));
  // Nothing within 10 m says nothing of a balloon whose size puts it at 9 m.
  reading.depth_m = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(
      localiser.RefutedByDepth(reading, VisionEstimate(Eigen::Vector3d(0.0, 0.0, 9.0), 0)));
}

TEST(BalloonLocaliser, OrdersByDepthAndMovesToWorld) {
  std::vector<BalloonEstimate> estimates(3);
  estimates[0].p_CT = {0, 0, 9};
  estimates[1].p_CT = {3, 0, 2};
  estimates[2].p_CT = {0, 1, 5};
  for (int i = 0; i < 3; ++i)
    estimates[i].track_id = i;
  BalloonLocaliser::OrderByDepth(estimates);
  EXPECT_EQ(estimates[0].track_id, 1);
  EXPECT_EQ(estimates[1].track_id, 2);
  EXPECT_EQ(estimates[2].track_id, 0);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.translation() = Eigen::Vector3d(10, 20, 3);
  X_WC.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  BalloonLocaliser::ToWorld(X_WC, estimates[0]);
  EXPECT_LT((estimates[0].p_WT - X_WC * estimates[0].p_CT).norm(), 1e-12);
}

TEST(BalloonLocaliser, RejectsBadParameters) {
  BalloonLocaliserParams params;
  params.diameter_m = 0;
  EXPECT_THROW(BalloonLocaliser(Camera640(), params), std::invalid_argument);
  params = {};
  params.max_depth_m = 0.1;
  EXPECT_THROW(BalloonLocaliser(Camera640(), params), std::invalid_argument);
}

}  // namespace
}  // namespace talon::perception
