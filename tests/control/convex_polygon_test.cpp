#include "control/geometry/convex_polygon.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

namespace talon::control {
namespace {

std::string ErrorOf(const std::vector<Eigen::Vector2d>& corners) {
  try {
    ConvexPolygon polygon(corners);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ConvexPolygon, BoxHasAreaCentroidAndCounterClockwiseEdges) {
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {90, 30});
  EXPECT_NEAR(box.Area_m2(), 2700.0, 1e-9);
  EXPECT_NEAR((box.Centroid_W() - Eigen::Vector2d(45, 15)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(box.SignedDistance_m({45, 15}), 15.0, 1e-12);
  EXPECT_NEAR(box.SignedDistance_m({1, 10}), 1.0, 1e-12);
  EXPECT_NEAR(box.SignedDistance_m({-2, 10}), -2.0, 1e-12);
  EXPECT_TRUE(box.Contains({90, 30}));
  EXPECT_FALSE(box.Contains({90.1, 30}));
}

TEST(ConvexPolygon, ClockwiseInputIsReordered) {
  const ConvexPolygon polygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  EXPECT_NEAR(polygon.Area_m2(), 1.0, 1e-12);
  EXPECT_GT(polygon.SignedDistance_m({0.5, 0.5}), 0.0);
}

TEST(ConvexPolygon, CollinearAndRepeatedCornersAreDropped) {
  const ConvexPolygon polygon({{0, 0}, {1, 0}, {2, 0}, {2, 0}, {2, 2}, {0, 2}});
  EXPECT_EQ(polygon.corners_W().size(), 4u);
}

TEST(ConvexPolygon, RejectsFewerThanThreeCorners) {
  EXPECT_NE(ErrorOf({{0, 0}, {1, 0}}).find("at least 3 corners"), std::string::npos);
}

TEST(ConvexPolygon, RejectsNonConvexNamingTheCorner) {
  // An L shape: the corner at (1, 1) turns the wrong way.
  const std::string error = ErrorOf({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  EXPECT_NE(error.find("not convex"), std::string::npos) << error;
  EXPECT_NE(error.find("(1, 1)"), std::string::npos) << error;
}

TEST(ConvexPolygon, RejectsSelfCrossingStar) {
  // A pentagram turns left at every corner but winds twice.
  std::vector<Eigen::Vector2d> star;
  for (int k = 0; k < 5; ++k) {
    const double angle = 2.0 * std::numbers::pi * (2 * k) / 5.0;
    star.emplace_back(std::cos(angle), std::sin(angle));
  }
  EXPECT_NE(ErrorOf(star).find("not convex"), std::string::npos);
}

TEST(ConvexPolygon, RejectsZeroAreaAndNaN) {
  EXPECT_NE(ErrorOf({{0, 0}, {1, 1}, {2, 2}}).find("zero area"), std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ErrorOf({{0, 0}, {1, nan}, {0, 1}}).find("not finite"), std::string::npos);
  EXPECT_THROW(ConvexPolygon::Box({0, 0}, {0, 5}), std::invalid_argument);
}

TEST(ConvexPolygon, ClipByHalfPlaneKeepsTheInsidePart) {
  // given the unit square clipped by x + y <= 1
  const ConvexPolygon square = ConvexPolygon::Box({0, 0}, {1, 1});
  const auto clipped = square.Clip(HalfPlane::Through({0.5, 0.5}, {1, 1}));
  // then a right triangle of area 1/2 is left
  ASSERT_TRUE(clipped.has_value());
  EXPECT_EQ(clipped->corners_W().size(), 3u);
  EXPECT_NEAR(clipped->Area_m2(), 0.5, 1e-12);
  // and clipping it all away leaves nothing
  EXPECT_FALSE(square.Clip(HalfPlane::Through({-1, 0}, {1, 0})).has_value());
  // and a plane that misses it keeps it whole
  EXPECT_NEAR(square.Clip(HalfPlane::Through({5, 0}, {1, 0}))->Area_m2(), 1.0, 1e-12);
}

TEST(ConvexPolygon, InsetOfTheArenaIsTheSearchArea) {
  const ConvexPolygon arena = ConvexPolygon::Box({0, 0}, {100, 40});
  const ConvexPolygon search = arena.Inset(5.0);
  EXPECT_NEAR(search.Area_m2(), 90.0 * 30.0, 1e-9);
  EXPECT_NEAR(search.SignedDistance_m({5, 20}), 0.0, 1e-9);
  EXPECT_THROW(arena.Inset(20.0), std::invalid_argument);
}

TEST(ConvexPolygon, InsetOfATriangleShrinksTheInscribedCircle) {
  // A 3-4-5 triangle has inradius 1; insetting by 0.5 leaves a similar triangle at scale 1/2.
  const ConvexPolygon triangle({{0, 0}, {4, 0}, {0, 3}});
  EXPECT_NEAR(triangle.Inset(0.5).Area_m2(), 6.0 * 0.25, 1e-9);
}

TEST(ConvexPolygon, ClippingByBothSidesOfALineConservesArea) {
  // given random convex polygons (points on an ellipse) and random lines through them
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<double> angles(3 + trial % 9);
    for (double& a : angles)
      a = 2.0 * std::numbers::pi * unit(rng);
    std::sort(angles.begin(), angles.end());
    std::vector<Eigen::Vector2d> corners;
    for (double a : angles)
      corners.emplace_back(50.0 * std::cos(a), 20.0 * std::sin(a));
    std::optional<ConvexPolygon> polygon;
    try {
      polygon.emplace(corners);
    } catch (const std::invalid_argument&) {
      continue;  // two angles close enough to make a sliver; not this test's concern
    }
    const Eigen::Vector2d through(40.0 * unit(rng) - 20.0, 16.0 * unit(rng) - 8.0);
    const double heading = 2.0 * std::numbers::pi * unit(rng);
    const Eigen::Vector2d normal(std::cos(heading), std::sin(heading));
    // when clipped by the line's two half-planes
    const auto one = polygon->Clip(HalfPlane::Through(through, normal));
    const auto other = polygon->Clip(HalfPlane::Through(through, -normal));
    // then the two parts add up to the whole, and each lies on its side
    const double area = (one ? one->Area_m2() : 0.0) + (other ? other->Area_m2() : 0.0);
    ASSERT_NEAR(area, polygon->Area_m2(), 1e-9 * polygon->Area_m2()) << "trial " << trial;
    if (one) {
      for (const auto& c : one->corners_W())
        ASSERT_LE(normal.dot(c - through), 1e-9);
    }
  }
}

TEST(ConvexPolygon, ClipSegmentKeepsThePartInside) {
  const ConvexPolygon square = ConvexPolygon::Box({0, 0}, {10, 10});
  const auto through = square.ClipSegment({-5, 5}, {15, 5});
  ASSERT_TRUE(through.has_value());
  EXPECT_NEAR((through->first - Eigen::Vector2d(0, 5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((through->second - Eigen::Vector2d(10, 5)).norm(), 0.0, 1e-12);
  const auto inside = square.ClipSegment({2, 2}, {3, 4});
  ASSERT_TRUE(inside.has_value());
  EXPECT_NEAR((inside->second - Eigen::Vector2d(3, 4)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(square.ClipSegment({-5, -1}, {15, -1}).has_value());
}

TEST(ConvexPolygon, LongestEdgeDirection) {
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {10, 30});
  EXPECT_NEAR(std::abs(box.LongestEdgeDirection_W().y()), 1.0, 1e-12);
}

TEST(ConvexPolygonTest, HullOfASquareWithInteriorAndCollinearPointsIsTheSquare) {
  const std::vector<Eigen::Vector2d> points = {{5, 5},  {0, 0}, {10, 0}, {5, 0},  {10, 10},
                                               {0, 10}, {0, 5}, {2, 7},  {10, 0}, {10, 4}};
  const auto hull = ConvexPolygon::Hull(points);
  ASSERT_TRUE(hull.has_value());
  ASSERT_EQ(hull->corners_W().size(), 4u);
  EXPECT_NEAR(hull->Area_m2(), 100.0, 1e-12);
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0),
                                        Eigen::Vector2d(10, 10), Eigen::Vector2d(0, 10)}) {
    const auto& c = hull->corners_W();
    EXPECT_TRUE(std::any_of(c.begin(), c.end(), [&](const auto& p) { return p == corner; }))
        << "missing corner (" << corner.x() << ", " << corner.y() << ")";
  }
}

TEST(ConvexPolygonTest, HullOfNoAreaIsNothing) {
  EXPECT_FALSE(ConvexPolygon::Hull({}).has_value());
  EXPECT_FALSE(ConvexPolygon::Hull({{1, 1}, {2, 2}}).has_value());
  EXPECT_FALSE(ConvexPolygon::Hull({{0, 0}, {1, 1}, {2, 2}, {3, 3}, {1, 1}}).has_value());
  EXPECT_FALSE(ConvexPolygon::Hull({{4, 4}, {4, 4}, {4, 4}}).has_value());
  EXPECT_THROW(ConvexPolygon::Hull({{0, 0}, {1, 0}, {0, std::nan("")}}), std::invalid_argument);
}

}  // namespace
}  // namespace talon::control
