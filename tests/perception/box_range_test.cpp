// Range from a box alone (BalloonLocaliser::LocaliseBox), against the pinhole's closed form,
// and the pipeline's kBoxSize mode for single-class DNN detections.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "perception/localisation/balloon_localiser.hpp"
#include "perception/pipeline/balloon_pipeline.hpp"
#include "perception/pipeline/detect_and_localise.hpp"

namespace talon::perception {
namespace {

constexpr double kDiameter_m = 0.45;

PinholeCamera Ideal640() {
  return PinholeCamera(CameraIntrinsics::FromHorizontalFov(640, 480, std::numbers::pi / 2));
}

// The image box of a ball of diameter D at range R and bearing theta on the horizon row of an
// ideal pinhole: across, its tangent rays at theta +- a, a = asin(D / 2R), meet the image at
// u = cx + f tan(theta +- a), exactly. The height given is the on-axis one, f tan(a) each
// way; off the axis the angle it spans is smaller than 2a, and LocaliseBox takes the larger.
cv::Rect2d ExactBox(const PinholeCamera& camera, double range_m, double bearing_rad) {
  const auto& k = camera.intrinsics();
  const double a = std::asin(0.5 * kDiameter_m / range_m);
  const double u0 = k.cx_px + k.fx_px * std::tan(bearing_rad - a);
  const double u1 = k.cx_px + k.fx_px * std::tan(bearing_rad + a);
  const double half_v = k.fy_px * std::tan(a);
  return {u0, k.cy_px - half_v, u1 - u0, 2 * half_v};
}

TEST(LocaliseBox, RangeFromTheBoxWidthMatchesThePinholeClosedForm) {
  const PinholeCamera camera = Ideal640();
  const BalloonLocaliser localiser(camera, {});
  for (const double range_m : {1.5, 4.0, 10.0, 25.0}) {
    for (const double bearing_deg : {0.0, 20.0, -35.0}) {
      const double bearing_rad = bearing_deg * std::numbers::pi / 180;
      const auto estimate = localiser.LocaliseBox(ExactBox(camera, range_m, bearing_rad));
      ASSERT_TRUE(estimate.has_value());
      EXPECT_NEAR(estimate->range_m, range_m, 1e-6 * range_m) << range_m << " " << bearing_deg;
      EXPECT_FALSE(estimate->depth_fused);
      // Uncertainty grows as R^2: sigma_L = L sigma_a / tan(a).
      const double a = std::asin(0.5 * kDiameter_m / range_m);
      const double sigma_a = 1.5 / camera.intrinsics().fx_px / std::sqrt(2.0);
      EXPECT_NEAR(estimate->range_sigma_m, range_m * sigma_a / std::tan(a), 1e-9);
    }
  }
  // On the axis: 2 f tan(asin(D / 2R)) pixels wide.
  const double f = camera.intrinsics().fx_px;
  const double width_px = 2 * f * std::tan(std::asin(0.5 * kDiameter_m / 8.0));
  const cv::Rect2d box(319.5 - width_px / 2, 239.5 - width_px / 2, width_px, width_px);
  EXPECT_NEAR(localiser.LocaliseBox(box)->range_m, 8.0 * 320 / f, 0.02);
}

TEST(LocaliseBox, ABoxCutByTheFrameKeepsItsRangeFromTheUncutSide) {
  const PinholeCamera camera = Ideal640();
  const BalloonLocaliser localiser(camera, {});
  cv::Rect2d box = ExactBox(camera, 5.0, 0.0);
  box.width *= 0.5;  // the right half is outside the frame
  const auto estimate = localiser.LocaliseBox(box);
  ASSERT_TRUE(estimate.has_value());
  // The height is measured at the cut box's centre column, a quarter of the ball off its
  // centre, where the chord is a little shorter: 0.03 % nearer, not the half the width says.
  EXPECT_NEAR(estimate->range_m, 5.0, 0.005 * 5.0);
  EXPECT_GT(estimate->range_m, 4.9);
  EXPECT_FALSE(localiser.LocaliseBox(cv::Rect2d(10, 10, 0, 5)).has_value());
}

TEST(LocaliseBox, FusesADepthReading) {
  const PinholeCamera camera = Ideal640();
  const BalloonLocaliser localiser(camera, {});
  cv::Rect2d box = ExactBox(camera, 6.0, 0.0);
  box.width *= 1.1;  // a loose DNN box puts it nearer; the depth camera knows better
  box.height *= 1.1;
  const auto vision = localiser.LocaliseBox(box);
  ASSERT_TRUE(vision.has_value());
  EXPECT_LT(vision->range_m, 5.6);
  DepthReading reading;
  reading.depth_m = 6.0 - 0.5 * kDiameter_m;  // the near surface on the axis
  reading.sigma_m = 0.02;
  const auto fused = localiser.LocaliseBox(box, reading);
  ASSERT_TRUE(fused.has_value());
  EXPECT_TRUE(fused->depth_fused);
  EXPECT_NEAR(fused->range_m, 6.0, 0.05);
}

// A detector that finds one box and no outline, as a single-class DNN does.
class OneBoxDetector final : public Detector {
 public:
  explicit OneBoxDetector(cv::Rect2d box) : box_(box) {}
  using Detector::Detect;
  std::vector<Detection> Detect(const cv::Mat&, const DetectorContext&) override {
    Detection d;
    d.box_px = box_;
    d.score = 0.9;
    return {d};
  }

 private:
  cv::Rect2d box_;
};

TEST(BoxLocalisation, BoxSizeRangesABoxTheColourClassesCannotSegment) {
  const PinholeCamera camera = Ideal640();
  const cv::Rect2d box = ExactBox(camera, 7.0, 0.0);
  const cv::Mat grey(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));  // no red anywhere
  const BalloonLocaliser localiser(camera, {});
  const ColourSegmenter segmenter({ColourClassSpec::Preset("red")});
  OneBoxDetector detector(box);
  const auto segmented = DetectAndLocalise(grey, detector, localiser, segmenter);
  ASSERT_EQ(segmented.size(), 1u);
  EXPECT_FALSE(segmented[0].estimate.has_value());
  const auto sized =
      DetectAndLocalise(grey, detector, localiser, segmenter, {}, BoxLocalisation::kBoxSize);
  ASSERT_TRUE(sized[0].estimate.has_value());
  EXPECT_NEAR(sized[0].estimate->range_m, 7.0, 1e-6);

  BalloonPipelineParams params;
  params.box_localisation = BoxLocalisation::kBoxSize;
  BalloonPipeline pipeline(camera.intrinsics(), params, std::make_unique<OneBoxDetector>(box));
  const auto& estimates = pipeline.Process(grey, 0.033, Eigen::Isometry3d::Identity());
  ASSERT_EQ(estimates.size(), 1u);
  EXPECT_NEAR(estimates[0].range_m, 7.0, 1e-6);
}

TEST(BoxLocalisation, APipelineWithAMissingModelIsAClearError) {
  BalloonPipelineParams params;
  params.dnn_model_path = "/nonexistent/balloon.onnx";
  try {
    BalloonPipeline pipeline(Ideal640().intrinsics(), params);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/balloon.onnx"), std::string::npos);
  }
}

}  // namespace
}  // namespace talon::perception
