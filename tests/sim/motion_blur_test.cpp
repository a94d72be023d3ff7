#include "sim/motion_blur.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sim/camera_renderer.hpp"
#include "sim/seeding.hpp"

namespace talon::sim {
namespace {

TEST(MotionBlur, BlurVectorIsFocalTimesRateTimesExposure) {
  // A level camera yawing left at w: about world z, which is -y in C.
  const double f_px = 320.0;
  const double w_rad_s = 1.2;
  const double exposure_s = 0.01;
  const Eigen::Vector2d yaw = BlurVector_px(f_px, {0, -w_rad_s, 0}, {0, 0, 0}, 10.0, exposure_s);
  EXPECT_NEAR(yaw.x(), f_px * w_rad_s * exposure_s, 1e-12);
  EXPECT_NEAR(yaw.y(), 0.0, 1e-12);
  // Sliding right at v past points at depth Z moves the image left by f v t / Z.
  const Eigen::Vector2d slide = BlurVector_px(f_px, {0, 0, 0}, {4.0, 0, 0}, 8.0, exposure_s);
  EXPECT_NEAR(slide.x(), -f_px * 4.0 * exposure_s / 8.0, 1e-12);
  // Turning about C's x tips the axis up (towards -y): still points move down the image, +v.
  const Eigen::Vector2d pitch = BlurVector_px(f_px, {0.5, 0, 0}, {0, 0, 0}, 10.0, exposure_s);
  EXPECT_NEAR(pitch.y(), f_px * 0.5 * exposure_s, 1e-12);
}

TEST(MotionBlur, APointIsSmearedOverTheBlurLength) {
  // given one bright pixel and an 8 px horizontal blur
  cv::Mat image(21, 41, CV_8UC3, cv::Scalar::all(0));
  image.at<cv::Vec3b>(10, 20) = cv::Vec3b(252, 252, 252);
  cv::Mat scratch;
  ApplyMotionBlur({8.0, 0.0}, image, scratch);
  // then it spreads over 8 + 1 pixels of its row, evenly, and nowhere else
  int lit = 0;
  for (int u = 0; u < image.cols; ++u) {
    const int value = image.at<cv::Vec3b>(10, u)[0];
    if (value > 0) {
      ++lit;
      EXPECT_NEAR(value, 252 / 9, 1);
    }
  }
  EXPECT_EQ(lit, 9);
  EXPECT_EQ(cv::countNonZero(image.reshape(1)), 9 * 3);
}

TEST(MotionBlur, EachPixelIsTheRoundedMeanOfItsShiftedCopies) {
  // given random levels in an image whose rows are no whole number of 16-byte blocks
  cv::Mat original(37, 101, CV_8UC3);
  cv::randu(original, cv::Scalar::all(0), cv::Scalar::all(256));
  for (const Eigen::Vector2d& blur_px : {Eigen::Vector2d(8.0, 0.0), Eigen::Vector2d(3.3, -2.1),
                                         Eigen::Vector2d(-12.0, 7.5), Eigen::Vector2d(60.0, 1.0)}) {
    // when it is blurred
    cv::Mat image = original.clone();
    cv::Mat scratch;
    ApplyMotionBlur(blur_px, image, scratch);
    // then each level is the mean of n = ceil(length) + 1 copies shifted evenly along the blur
    // (at most 40 px), to the nearest pixel, the edge extended: (sum + n / 2) / n, divided as
    // a multiply by ceil(65536 / n) and a shift
    const Eigen::Vector2d blur = blur_px * (std::min(blur_px.norm(), 40.0) / blur_px.norm());
    const int taps = static_cast<int>(std::ceil(blur.norm())) + 1;
    int wrong = 0;
    for (int v = 0; v < image.rows; ++v) {
      for (int u = 0; u < image.cols; ++u) {
        for (int c = 0; c < 3; ++c) {
          std::uint32_t sum = taps / 2;
          for (int k = 0; k < taps; ++k) {
            const Eigen::Vector2d shift = blur * (static_cast<double>(k) / (taps - 1) - 0.5);
            const int x =
                std::clamp(u + static_cast<int>(std::lround(shift.x())), 0, image.cols - 1);
            const int y =
                std::clamp(v + static_cast<int>(std::lround(shift.y())), 0, image.rows - 1);
            sum += original.at<cv::Vec3b>(y, x)[c];
          }
          const std::uint32_t want = (sum * ((65536U + taps - 1) / taps)) >> 16;
          wrong += image.at<cv::Vec3b>(v, u)[c] != want;
        }
      }
    }
    EXPECT_EQ(wrong, 0) << blur_px.transpose();
  }
}

TEST(MotionBlur, UnderAPixelNothingHappens) {
  cv::Mat image(10, 10, CV_8UC3, cv::Scalar::all(0));
  image.at<cv::Vec3b>(5, 5) = cv::Vec3b(200, 200, 200);
  const cv::Mat before = image.clone();
  cv::Mat scratch;
  ApplyMotionBlur({0.7, 0.5}, image, scratch);
  EXPECT_EQ(cv::norm(image, before, cv::NORM_INF), 0.0);
}

// The rendered edge of a balloon, row by row: columns where the row differs from the same
// row of the empty scene.
int Spread_px(const cv::Mat& image, const cv::Mat& empty, int row) {
  int first = -1, last = -1;
  for (int u = 0; u < image.cols; ++u) {
    const cv::Vec3b a = image.at<cv::Vec3b>(row, u);
    const cv::Vec3b b = empty.at<cv::Vec3b>(row, u);
    if (std::abs(a[2] - b[2]) + std::abs(a[1] - b[1]) > 6) {
      if (first < 0) first = u;
      last = u;
    }
  }
  return first < 0 ? 0 : last - first + 1;
}

TEST(MotionBlur, RenderedBalloonWidensByFocalTimesYawRateTimesExposure) {
  // given a camera with a fixed 20 ms exposure, blur its only flaw, yawing at 1 rad/s
  CameraSpec spec = CameraSpec::Forward().Flawless();
  spec.motion_blur = true;
  spec.exposure_s = spec.reference_exposure_s = 0.02;
  ArenaSpec arena;
  SceneView empty_scene;
  empty_scene.arena = arena;
  SceneView scene = empty_scene;
  // A balloon against the sky, 1 m above the camera's axis at 10 m: row 239.5 - 32.
  SceneView::Balloon balloon;
  balloon.p_WT = {60, 20, 6};
  balloon.radius_m = 0.5;
  balloon.colour = Colour{220, 20, 20};
  balloon.p_W_base = balloon.p_W_pole_top = balloon.p_WT;
  balloon.pole_radius_m = 0.0;
  scene.balloons.push_back(balloon);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = -Eigen::Vector3d::UnitY();
  X_WC.linear().col(1) = -Eigen::Vector3d::UnitZ();
  X_WC.linear().col(2) = Eigen::Vector3d::UnitX();
  X_WC.translation() = Eigen::Vector3d(50, 20, 5);
  auto render = [&](const SceneView& view, const CameraRenderer::Motion& motion) {
    CameraRenderer renderer(spec, arena, 1, MakeNoiseSource(1, "camera"));
    cv::Mat image;
    renderer.Render(X_WC, view, -1, motion, 0.0, image);
    return image;
  };
  const CameraRenderer::Motion yawing{.w_C = {0, -1.0, 0}};
  const int still = Spread_px(render(scene, {}), render(empty_scene, {}), 207);
  const int blurred = Spread_px(render(scene, yawing), render(empty_scene, yawing), 207);
  // then the silhouette through its centre row is f w t = 320 * 1 * 0.02 = 6.4 px wider
  EXPECT_GT(still, 25);
  EXPECT_NEAR(blurred - still, 6.4, 1.0);
}

}  // namespace
}  // namespace talon::sim
