#include "perception/detection/colour_and_shape_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "sphere_scene.hpp"

namespace talon::perception {
namespace {

using testing::Background;
using testing::kGreenBgr;
using testing::kRedBgr;
using testing::kWhiteBgr;
using testing::PointOffAxis;
using testing::RenderScene;
using testing::SceneBalloon;
using testing::SceneOptions;
using testing::TrueSphereBox;

constexpr double kDeg = std::numbers::pi / 180.0;

PinholeCamera Camera640() {
  return PinholeCamera(CameraIntrinsics::FromHorizontalFov(640, 480, 90 * kDeg));
}

ColourAndShapeDetector AllColours() {
  return ColourAndShapeDetector(
      ColourAndShapeDetectorParams::ForColours({"red", "green", "white"}));
}

double MaxEdgeError(const cv::Rect2d& a, const cv::Rect2d& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.br().x - b.br().x),
                   std::abs(a.br().y - b.br().y)});
}

struct ColourCase {
  const char* name;
  cv::Vec3d colour_bgr;
  int class_id;
  Background background;
};

class DetectsColourAgainstBackground : public ::testing::TestWithParam<ColourCase> {};

TEST_P(DetectsColourAgainstBackground, OneDetectionOfTheRightClassWithBoxWithinTwoPixels) {
  const ColourCase& c = GetParam();
  const PinholeCamera camera = Camera640();
  auto detector = AllColours();
  for (double range_m : {4.0, 8.0, 15.0}) {
    for (double off_axis_deg : {0.0, 25.0, 40.0}) {
      // given a balloon drawn by exact sphere projection, off axis toward the lower right
      const Eigen::Vector3d p_CT = PointOffAxis(range_m, off_axis_deg * kDeg, 0.6);
      SceneOptions options;
      options.background = c.background;
      options.seed = static_cast<std::uint64_t>(range_m * 10 + off_axis_deg);
      const cv::Mat image = RenderScene(camera, {{p_CT, 0.225, c.colour_bgr}}, options);
      // when detected
      const auto detections = detector.Detect(image);
      // then exactly one, of its colour, with the box within 2 px of the true silhouette's
      ASSERT_EQ(detections.size(), 1u)
          << c.name << " at " << range_m << " m, " << off_axis_deg << " deg";
      EXPECT_EQ(detections[0].class_id, c.class_id);
      EXPECT_LE(MaxEdgeError(detections[0].box_px, TrueSphereBox(camera, p_CT, 0.225)), 2.0)
          << c.name << " at " << range_m << " m, " << off_axis_deg << " deg";
      EXPECT_GT(detections[0].outline_px.size(), 10u);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    ColourAndShapeDetector, DetectsColourAgainstBackground,
    ::testing::Values(ColourCase{"red_sky", kRedBgr, 0, Background::kSky},
                      ColourCase{"red_ground", kRedBgr, 0, Background::kGround},
                      ColourCase{"green_sky", kGreenBgr, 1, Background::kSky},
                      ColourCase{"green_ground", kGreenBgr, 1, Background::kGround},
                      ColourCase{"white_sky", kWhiteBgr, 2, Background::kSky},
                      ColourCase{"white_ground", kWhiteBgr, 2, Background::kGround}),
    [](const ::testing::TestParamInfo<ColourCase>& info) { return std::string(info.param.name); });

TEST(ColourAndShapeDetector, FindsSmallFarBalloons) {
  // 30 m away a 0.45 m balloon spans under 5 px at 640x480 and 90 degrees.
  const PinholeCamera camera = Camera640();
  auto detector = AllColours();
  for (const cv::Vec3d& colour : {kRedBgr, kGreenBgr, kWhiteBgr}) {
    const Eigen::Vector3d p_CT = PointOffAxis(30.0, 10 * kDeg, 2.0);
    SceneOptions options;
    options.background = colour == kWhiteBgr ? Background::kGround : Background::kSky;
    const auto detections = detector.Detect(RenderScene(camera, {{p_CT, 0.225, colour}}, options));
    ASSERT_EQ(detections.size(), 1u) << colour;
    EXPECT_LE(MaxEdgeError(detections[0].box_px, TrueSphereBox(camera, p_CT, 0.225)), 2.0);
  }
}

TEST(ColourAndShapeDetector, FindsNothingInPlainSkyOrGround) {
  const PinholeCamera camera = Camera640();
  auto detector = AllColours();
  for (Background background : {Background::kSky, Background::kGround, Background::kHorizon}) {
    SceneOptions options;
    options.background = background;
    options.noise_std = 4.0;
    EXPECT_TRUE(detector.Detect(RenderScene(camera, {}, options)).empty());
  }
}

TEST(ColourAndShapeDetector, PaleSkyColouredDiscIsNotAWhiteBalloon) {
  // given a round patch of the pale near-horizon sky colour against deeper sky: it passes a
  // plain low-saturation, high-value threshold, but is bluish, as sky is
  const PinholeCamera camera = Camera640();
  auto detector = AllColours();
  SceneOptions options;
  const cv::Vec3d pale_sky(244, 232, 220);
  const cv::Mat image = RenderScene(camera, {{{0.3, -1.5, 8.0}, 0.4, pale_sky}}, options);
  // then the whiteness cue rejects it
  EXPECT_TRUE(detector.Detect(image).empty());
  // and a white balloon in the same place is found
  const cv::Mat white = RenderScene(camera, {{{0.3, -1.5, 8.0}, 0.4, kWhiteBgr}}, options);
  EXPECT_EQ(detector.Detect(white).size(), 1u);
}

TEST(ColourAndShapeDetector, HorizonPriorAsksWhiteInTheSkyToStandOutFromBlueSky) {
  // given a white disc against a neutral grey surround (a storm cloud, or concrete): it has
  // local contrast, but its surround is no bluer than it is
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(150, 150, 150));
  cv::circle(image, {320, 200}, 20, cv::Scalar(246, 246, 246), cv::FILLED, cv::LINE_AA);
  auto detector = AllColours();
  // when the horizon prior puts it in the sky, then it is not taken for a balloon
  DetectorContext sky;
  sky.horizon_row_px = 400;
  EXPECT_TRUE(detector.Detect(image, sky).empty());
  // when the horizon prior puts it against the ground, then it is
  DetectorContext ground;
  ground.horizon_row_px = 100;
  EXPECT_EQ(detector.Detect(image, ground).size(), 1u);
  // and against blue sky above the horizon it is found too
  cv::Mat blue(480, 640, CV_8UC3, cv::Scalar(235, 195, 150));
  cv::circle(blue, {320, 200}, 20, cv::Scalar(246, 246, 246), cv::FILLED, cv::LINE_AA);
  EXPECT_EQ(detector.Detect(blue, sky).size(), 1u);
}

TEST(ColourAndShapeDetector, RedNeedsBothHueRanges) {
  const PinholeCamera camera = Camera640();
  const cv::Vec3d red_low_hue(20, 45, 205);   // hue about 4
  const cv::Vec3d red_high_hue(75, 25, 205);  // hue about 173
  SceneOptions options;
  const cv::Mat image = RenderScene(
      camera, {{{-1.5, 0, 8}, 0.225, red_low_hue}, {{1.5, 0, 8}, 0.225, red_high_hue}}, options);
  auto both = AllColours();
  EXPECT_EQ(both.Detect(image).size(), 2u);
  auto params = ColourAndShapeDetectorParams::ForColours({"red"});
  params.colours[0].hsv_ranges.pop_back();
  ColourAndShapeDetector low_only(params);
  const auto detections = low_only.Detect(image);
  ASSERT_EQ(detections.size(), 1u);
  EXPECT_LT(detections[0].box_px.x, 320);
}

TEST(ColourAndShapeDetector, RejectsElongatedNonConvexAndTinyBlobs) {
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(235, 200, 160));
  const cv::Scalar red(40, 35, 205);
  cv::rectangle(image, {100, 100}, {108, 200}, red, cv::FILLED);    // a pole
  cv::ellipse(image, {320, 240}, {40, 40}, 0, 30, 330, red, 12);    // a "C"
  cv::circle(image, {500, 100}, 1, red, cv::FILLED);                // 3 px speck
  cv::circle(image, {500, 300}, 15, red, cv::FILLED, cv::LINE_AA);  // a balloon
  auto detector = AllColours();
  const auto detections = detector.Detect(image);
  ASSERT_EQ(detections.size(), 1u);
  EXPECT_NEAR(detections[0].box_px.x + 0.5 * detections[0].box_px.width, 500, 1.0);
}

TEST(ColourAndShapeDetector, FindsFiveBalloonsAt1280x720) {
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(1280, 720, 90 * kDeg));
  SceneOptions options;
  options.background = Background::kHorizon;
  options.horizon_row_px = 330;
  const std::vector<SceneBalloon> balloons = {{{-4, -0.5, 12}, 0.225, kRedBgr},
                                              {{-1, 0.4, 7}, 0.225, kGreenBgr},
                                              {{2, -1.0, 9}, 0.225, kWhiteBgr},
                                              {{4, 0.8, 14}, 0.225, kRedBgr},
                                              {{0.5, 1.5, 5}, 0.225, kWhiteBgr}};
  const cv::Mat image = RenderScene(camera, balloons, options);
  auto detector = AllColours();
  DetectorContext context;
  context.horizon_row_px = 330;
  const auto detections = detector.Detect(image, context);
  ASSERT_EQ(detections.size(), balloons.size());
  for (const auto& balloon : balloons) {
    const cv::Rect2d truth = TrueSphereBox(camera, balloon.p_CT, balloon.radius_m);
    const bool found = std::any_of(detections.begin(), detections.end(), [&](const auto& d) {
      return MaxEdgeError(d.box_px, truth) <= 2.0;
    });
    EXPECT_TRUE(found) << "balloon at " << balloon.p_CT.transpose();
  }
}

TEST(ColourAndShapeDetector, BadConfigurationThrowsClearly) {
  EXPECT_THROW(ColourAndShapeDetector(ColourAndShapeDetectorParams{}), std::invalid_argument);
  try {
    ColourAndShapeDetectorParams::ForColours({"purple"});
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("red, green, white"), std::string::npos);
  }
  auto params = ColourAndShapeDetectorParams::ForColours({"red"});
  params.coarse_stride = -1;
  EXPECT_THROW(ColourAndShapeDetector{params}, std::invalid_argument);
  params = ColourAndShapeDetectorParams::ForColours({"red"});
  params.colours[0].hsv_ranges[0].h_max = 200;
  EXPECT_THROW(ColourAndShapeDetector{params}, std::invalid_argument);
  EXPECT_THROW(ColourAndShapeDetectorParams::FromFile("/nonexistent/detector.json"),
               std::invalid_argument);
}

TEST(ColourAndShapeDetector, RejectsImagesThatAreNotBgr) {
  auto detector = AllColours();
  EXPECT_THROW(detector.Detect(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(detector.Detect(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0))), std::invalid_argument);
}

TEST(ColourAndShapeDetectorParams, ReadsJsonConfiguration) {
  const std::string path = ::testing::TempDir() + "talon_detector_config.json";
  {
    std::ofstream file(path);
    file << R"({"coarse_stride": 1, "min_circularity": 0.5,
      "colours": ["green", {"name": "orange", "hsv_ranges": [[8, 22, 120, 255, 80, 255]]}]})";
  }
  const auto params = ColourAndShapeDetectorParams::FromFile(path);
  EXPECT_EQ(params.coarse_stride, 1);
  EXPECT_DOUBLE_EQ(params.min_circularity, 0.5);
  ASSERT_EQ(params.colours.size(), 2u);
  EXPECT_EQ(params.colours[0].name, "green");
  EXPECT_EQ(params.colours[1].name, "orange");
  EXPECT_DOUBLE_EQ(params.colours[1].hsv_ranges[0].h_max, 22);
  std::ofstream(path) << R"({"colours": [{"name": "x", "hsv_ranges": [[1, 2, 3]]}]})";
  EXPECT_THROW(ColourAndShapeDetectorParams::FromFile(path), std::invalid_argument);
}

}  // namespace
}  // namespace talon::perception
