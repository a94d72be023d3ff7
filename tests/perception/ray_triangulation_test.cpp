#include "perception/localisation/ray_triangulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace talon::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(RayTriangulation, TwoRaysThroughAPointMeetThere) {
  const Eigen::Vector3d p_W(20.0, 5.0, 3.0);
  RayTriangulation rays;
  const Eigen::Vector3d a_W(0.0, 0.0, 4.0), b_W(0.0, 3.0, 4.0);
  rays.Add(a_W, p_W - a_W);
  rays.Add(b_W, 2.5 * (p_W - b_W));  // any length
  const auto found_W = rays.Point_W(0.0);
  ASSERT_TRUE(found_W);
  EXPECT_NEAR((*found_W - p_W).norm(), 0.0, 1e-9);
  // The span is the angle the two sightings subtend at the point.
  const double expected_rad = std::acos((p_W - a_W).normalized().dot((p_W - b_W).normalized()));
  EXPECT_NEAR(rays.span_rad(), expected_rad, 1e-12);
}

TEST(RayTriangulation, ASweepPastAFarObjectPutsItAtItsTrueDistance) {
  // A camera flying 2 m/s across the line of sight, 30 frames a second for 2 s, at an object
  // 24 m off: the triangulated point is the object, whatever a size-based range would say.
  const Eigen::Vector3d object_W(24.0, 0.0, 0.5);
  RayTriangulation rays;
  for (int frame = 0; frame <= 60; ++frame) {
    const Eigen::Vector3d camera_W(0.0, -2.0 + frame * (2.0 / 30.0), 4.0);
    rays.Add(camera_W, object_W - camera_W);
  }
  EXPECT_EQ(rays.rays(), 61);
  // The span is the angle between the end rays, (24, 2, -3.5) and (24, -2, -3.5).
  EXPECT_NEAR(rays.span_rad(), std::acos((576.0 - 4.0 + 12.25) / (576.0 + 4.0 + 12.25)), 1e-12);
  const auto found_W = rays.Point_W(3.0 * kDeg);
  ASSERT_TRUE(found_W);
  EXPECT_NEAR((*found_W - object_W).norm(), 0.0, 1e-9);
}

TEST(RayTriangulation, RaysFromOnePlaceOrAlongOneLineGiveNoPoint) {
  RayTriangulation along;
  for (int frame = 0; frame < 10; ++frame) {
    along.Add(Eigen::Vector3d(frame * 0.1, 0.0, 4.0), Eigen::Vector3d::UnitX());
  }
  EXPECT_DOUBLE_EQ(along.span_rad(), 0.0);
  EXPECT_FALSE(along.Point_W(0.0));

  RayTriangulation one;
  one.Add(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  EXPECT_FALSE(one.Point_W(0.0));
}

TEST(RayTriangulation, TooLittleSpanGivesNoPoint) {
  RayTriangulation rays;
  rays.Add(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.0, 0.0));
  rays.Add(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, std::tan(2.0 * kDeg), 0.0));
  EXPECT_NEAR(rays.span_rad(), 2.0 * kDeg, 1e-12);
  EXPECT_FALSE(rays.Point_W(3.0 * kDeg));
  EXPECT_TRUE(rays.Point_W(1.0 * kDeg));
}

TEST(RayTriangulation, ZeroAndNonFiniteRaysAreIgnored) {
  RayTriangulation rays;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  rays.Add(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  rays.Add(Eigen::Vector3d(nan, 0.0, 0.0), Eigen::Vector3d::UnitX());
  rays.Add(Eigen::Vector3d::Zero(), Eigen::Vector3d(nan, 1.0, 0.0));
  EXPECT_EQ(rays.rays(), 0);
  EXPECT_FALSE(rays.Point_W(0.0));
}

}  // namespace
}  // namespace talon::perception
