#include "perception/camera/pinhole_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace talon::perception {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(CameraIntrinsics, FromHorizontalFovGivesSquarePixelsAndCentredPrincipalPoint) {
  const auto intrinsics = CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2);
  EXPECT_DOUBLE_EQ(intrinsics.fx_px, 320.0);
  EXPECT_DOUBLE_EQ(intrinsics.fy_px, 320.0);
  EXPECT_DOUBLE_EQ(intrinsics.cx_px, 319.5);
  EXPECT_DOUBLE_EQ(intrinsics.cy_px, 239.5);
  EXPECT_NEAR(intrinsics.HorizontalFov_rad(), kPi / 2, 1e-12);
}

TEST(CameraIntrinsics, FromHorizontalFovRejectsBadInput) {
  EXPECT_THROW(CameraIntrinsics::FromHorizontalFov(0, 480, 1.0), std::invalid_argument);
  EXPECT_THROW(CameraIntrinsics::FromHorizontalFov(640, 480, 0.0), std::invalid_argument);
  EXPECT_THROW(CameraIntrinsics::FromHorizontalFov(640, 480, kPi), std::invalid_argument);
  EXPECT_THROW(CameraIntrinsics::FromHorizontalFov(640, 480, std::nan("")), std::invalid_argument);
}

TEST(PinholeCamera, RejectsDefaultIntrinsicsWithClearMessage) {
  try {
    PinholeCamera camera{CameraIntrinsics{}};
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("fx_px"), std::string::npos) << error.what();
  }
  CameraIntrinsics nan_distortion = CameraIntrinsics::FromHorizontalFov(640, 480, 1.0);
  nan_distortion.distortion.k2 = std::nan("");
  EXPECT_THROW(PinholeCamera{nan_distortion}, std::invalid_argument);
}

TEST(PinholeCamera, ProjectsOpticalAxisToPrincipalPointAndEdgeRaysToImageEdges) {
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2));
  const auto centre = camera.ProjectToPixel({0, 0, 5});
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->x(), 319.5, 1e-12);
  EXPECT_NEAR(centre->y(), 239.5, 1e-12);
  // 45 degrees right of the axis is the right edge of a 90 degree camera.
  const auto right_edge = camera.ProjectToPixel({1, 0, 1});
  ASSERT_TRUE(right_edge.has_value());
  EXPECT_NEAR(right_edge->x(), 639.5, 1e-12);
  EXPECT_FALSE(camera.IsInImage(*right_edge));
  EXPECT_TRUE(camera.IsInImage({639.49, 479.49}));
  EXPECT_TRUE(camera.IsInImage({-0.5, -0.5}));
  EXPECT_FALSE(camera.IsInImage({-0.51, 10}));
}

TEST(PinholeCamera, PointsBehindOrOnCameraPlaneDoNotProject) {
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(640, 480, 1.2));
  EXPECT_FALSE(camera.ProjectToPixel({0, 0, 0}).has_value());
  EXPECT_FALSE(camera.ProjectToPixel({1, 1, -2}).has_value());
}

TEST(PinholeCamera, RayMatchesGuidanceLawFormula) {
  // o = (px, py, f) / norm with px, py measured from the principal point.
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(1280, 720, 1.5));
  const Eigen::Vector2d pixel(1000.0, 100.0);
  const auto& k = camera.intrinsics();
  const Eigen::Vector3d expected =
      Eigen::Vector3d(pixel.x() - k.cx_px, pixel.y() - k.cy_px, k.fx_px).normalized();
  EXPECT_LT((camera.PixelToRay_C(pixel) - expected).norm(), 1e-12);
}

TEST(PinholeCamera, RayAndProjectionAreInverseWithDistortion) {
  CameraIntrinsics intrinsics = CameraIntrinsics::FromHorizontalFov(640, 480, 1.6);
  intrinsics.fy_px *= 1.01;
  intrinsics.cx_px += 3.0;
  intrinsics.distortion = {-0.28, 0.07, 0.001, -0.0015, -0.005};
  const PinholeCamera camera(intrinsics);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 639.0);
  std::uniform_real_distribution<double> v(0.0, 479.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2d pixel(u(rng), v(rng));
    const Eigen::Vector3d ray_C = camera.PixelToRay_C(pixel);
    EXPECT_NEAR(ray_C.norm(), 1.0, 1e-12);
    const auto back = camera.ProjectToPixel(7.0 * ray_C);
    ASSERT_TRUE(back.has_value());
    EXPECT_LT((*back - pixel).norm(), 1e-6) << "pixel " << pixel.transpose();
  }
}

TEST(PinholeCamera, BarrelDistortionPullsOffAxisPointsInward) {
  CameraIntrinsics intrinsics = CameraIntrinsics::FromHorizontalFov(640, 480, 1.6);
  const PinholeCamera ideal(intrinsics);
  intrinsics.distortion.k1 = -0.2;
  const PinholeCamera barrel(intrinsics);
  const Eigen::Vector3d p_CP(2.0, 1.0, 4.0);
  EXPECT_LT((*barrel.ProjectToPixel(p_CP) - Eigen::Vector2d(319.5, 239.5)).norm(),
            (*ideal.ProjectToPixel(p_CP) - Eigen::Vector2d(319.5, 239.5)).norm());
  EXPECT_LT(
      (barrel.UndistortPixel(*barrel.ProjectToPixel(p_CP)) - *ideal.ProjectToPixel(p_CP)).norm(),
      1e-6);
}

TEST(PinholeCamera, ProjectsWorldPointFromCameraPose) {
  const PinholeCamera camera(CameraIntrinsics::FromHorizontalFov(640, 480, kPi / 2));
  // Camera at (1, 2, 3) in W looking along world +x: C's z = W's x, C's x = -W's y,
  // C's y = -W's z.
  Eigen::Matrix3d R_WC;
  R_WC.col(0) = Eigen::Vector3d(0, -1, 0);
  R_WC.col(1) = Eigen::Vector3d(0, 0, -1);
  R_WC.col(2) = Eigen::Vector3d(1, 0, 0);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WC;
  X_WC.translation() = Eigen::Vector3d(1, 2, 3);
  const auto pixel = camera.ProjectWorldPointToPixel(X_WC, {11, 2, 3});
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR(pixel->x(), 319.5, 1e-9);
  EXPECT_NEAR(pixel->y(), 239.5, 1e-9);
  // A point to the world's left (+y) appears left in the image (smaller u).
  EXPECT_LT(camera.ProjectWorldPointToPixel(X_WC, {11, 3, 3})->x(), 319.5);
}

}  // namespace
}  // namespace talon::perception
