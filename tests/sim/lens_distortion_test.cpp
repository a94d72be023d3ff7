#include "sim/lens_distortion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "sim/camera_renderer.hpp"
#include "sim/seeding.hpp"

namespace talon::sim {
namespace {

perception::PinholeCamera DefaultLens() {
  const CameraSpec spec = CameraSpec::Forward();
  perception::CameraIntrinsics k =
      perception::CameraIntrinsics::FromHorizontalFov(spec.width_px, spec.height_px, spec.hfov_rad);
  k.distortion = spec.distortion;
  return perception::PinholeCamera(k);
}

// OpenCV's own projection of p_C through the same calibration, the closed form to match.
cv::Point2d OpenCvPixel(const perception::PinholeCamera& camera, const Eigen::Vector3d& p_C) {
  const perception::CameraIntrinsics& k = camera.intrinsics();
  const cv::Matx33d K(k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  const auto& d = k.distortion;
  const std::vector<double> coefficients = {d.k1, d.k2, d.p1, d.p2, d.k3};
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(std::vector<cv::Point3d>{{p_C.x(), p_C.y(), p_C.z()}}, cv::Vec3d(0, 0, 0),
                    cv::Vec3d(0, 0, 0), K, coefficients, pixels);
  return pixels.front();
}

TEST(LensDistortion, CameraModelProjectsAsOpenCvDoes) {
  const perception::PinholeCamera lens = DefaultLens();
  for (const Eigen::Vector3d& p_C : {Eigen::Vector3d(0, 0, 5), Eigen::Vector3d(4, 3, 5),
                                     Eigen::Vector3d(-4.5, 2, 4), Eigen::Vector3d(1, -3.6, 5)}) {
    const Eigen::Vector2d ours = *lens.ProjectToPixel(p_C);
    const cv::Point2d theirs = OpenCvPixel(lens, p_C);
    EXPECT_NEAR(ours.x(), theirs.x, 1e-6);
    EXPECT_NEAR(ours.y(), theirs.y, 1e-6);
  }
}

TEST(LensDistortion, IdealImageCoversEveryPixelOfTheLens) {
  const perception::PinholeCamera lens = DefaultLens();
  const LensDistortion distortion(lens);
  const perception::PinholeCamera& ideal = distortion.ideal();
  EXPECT_TRUE(ideal.intrinsics().distortion.IsZero());
  EXPECT_EQ(ideal.intrinsics().fx_px, lens.intrinsics().fx_px);
  // barrel distortion: the corners see further out than a pinhole of the same focal length
  EXPECT_GT(ideal.intrinsics().width_px, lens.intrinsics().width_px);
  for (const Eigen::Vector2d& corner :
       {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(639.5, -0.5), Eigen::Vector2d(639.5, 479.5),
        Eigen::Vector2d(-0.5, 479.5), Eigen::Vector2d(319.5, -0.5)}) {
    const Eigen::Vector3d ray_C = lens.PixelToRay_C(corner);
    EXPECT_TRUE(ideal.IsInImage(*ideal.ProjectToPixel(ray_C)));
  }
}

TEST(LensDistortion, EveryPixelTakesTheIdealPixelNearestItsRay) {
  // given an ideal image of random levels, so every pixel is told apart
  const perception::PinholeCamera lens = DefaultLens();
  const LensDistortion distortion(lens);
  const perception::CameraIntrinsics& ideal = distortion.ideal().intrinsics();
  cv::Mat ideal_image(ideal.height_px, ideal.width_px, CV_8UC3);
  cv::randu(ideal_image, cv::Scalar::all(0), cv::Scalar::all(256));
  // when it is distorted (twice, over a dirty image: every byte must be written)
  cv::Mat image(lens.intrinsics().height_px, lens.intrinsics().width_px, CV_8UC3,
                cv::Scalar::all(7));
  distortion.Apply(ideal_image, image);
  distortion.Apply(ideal_image, image);
  // then each lens pixel holds the ideal pixel nearest to where its ray meets the ideal image
  int wrong = 0;
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      const Eigen::Vector2d xy = lens.PixelToNormalised({u, v});
      const int x = static_cast<int>(std::lround(ideal.fx_px * xy.x() + ideal.cx_px));
      const int y = static_cast<int>(std::lround(ideal.fy_px * xy.y() + ideal.cy_px));
      ASSERT_TRUE(x >= 0 && x < ideal.width_px && y >= 0 && y < ideal.height_px) << u << "," << v;
      wrong += image.at<cv::Vec3b>(v, u) != ideal_image.at<cv::Vec3b>(y, x);
    }
  }
  EXPECT_EQ(wrong, 0);
}

TEST(LensDistortion, BytePermutesGiveTheRunsPathsImage) {
  if (!ByteGather::Supported()) GTEST_SKIP() << "no AVX-512 VBMI on this machine";
  // given an ideal image of random levels and the lens both ways
  const perception::PinholeCamera lens = DefaultLens();
  const LensDistortion permutes(lens);
  LensDistortion runs(lens);
  runs.UseRunsPath();
  const perception::CameraIntrinsics& ideal = permutes.ideal().intrinsics();
  cv::Mat ideal_image(ideal.height_px, ideal.width_px, CV_8UC3);
  cv::randu(ideal_image, cv::Scalar::all(0), cv::Scalar::all(256));
  // when each distorts it
  cv::Mat by_permutes;
  cv::Mat by_runs;
  permutes.Apply(ideal_image, by_permutes);
  runs.Apply(ideal_image, by_runs);
  // then the images are the same to the bit
  EXPECT_EQ(cv::norm(by_permutes, by_runs, cv::NORM_INF), 0.0);
}

TEST(LensDistortion, BalloonIsRenderedWhereOpenCvProjectsIt) {
  // given a lens-only camera (no noise, blur or exposure control) and a balloon near the
  // image's corner, where the lens moves it most
  CameraSpec spec = CameraSpec::Forward().Flawless();
  spec.distortion = CameraSpec::Forward().distortion;
  ArenaSpec arena;
  CameraRenderer renderer(spec, arena, 1, MakeNoiseSource(1, "camera"));
  SceneView scene;
  scene.arena = arena;
  scene.lighting.ambient = 1.0;  // flat shading: the blob's centroid is its centre
  scene.lighting.sun_intensity = 0.0;
  SceneView::Balloon balloon;
  balloon.radius_m = 0.1;
  balloon.colour = Colour{220, 20, 20};
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  // camera axes are world axes
  X_WC.translation() = Eigen::Vector3d(50, 20, 10);
  const Eigen::Vector3d p_CT(3.6, 2.5, 5.0);
  balloon.p_WT = X_WC * p_CT;
  balloon.p_W_base = balloon.p_W_pole_top = balloon.p_WT;
  balloon.pole_radius_m = 0.0;
  scene.balloons.push_back(balloon);
  // when it is rendered
  cv::Mat image;
  renderer.Render(X_WC, scene, -1, {}, 0.0, image);
  // then the red blob's centroid is where cv::projectPoints puts the balloon's centre
  cv::Mat red;
  cv::inRange(image, cv::Scalar(0, 0, 150), cv::Scalar(60, 60, 255), red);
  const cv::Moments m = cv::moments(red, true);
  ASSERT_GT(m.m00, 50.0);
  const cv::Point2d expected = OpenCvPixel(renderer.camera(), p_CT);
  EXPECT_NEAR(m.m10 / m.m00, expected.x, 0.75);
  EXPECT_NEAR(m.m01 / m.m00, expected.y, 0.75);
  // and an undistorted projection would have missed it by far more
  const double fx = renderer.camera().intrinsics().fx_px;
  const cv::Point2d pinhole(fx * p_CT.x() / p_CT.z() + 319.5, fx * p_CT.y() / p_CT.z() + 239.5);
  EXPECT_GT(cv::norm(pinhole - expected), 15.0);
}

}  // namespace
}  // namespace talon::sim
