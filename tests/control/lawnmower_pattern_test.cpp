#include "control/search/lawnmower_pattern.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace talon::control {
namespace {

// Every point of the area, sampled at random, lies within half a lane of the path.
void ExpectCoveredWithinHalfALane(const ConvexPolygon& area, const LawnmowerPattern& pattern,
                                  std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Eigen::Vector2d ex = area.ExtentAlong(Eigen::Vector2d::UnitX());
  const Eigen::Vector2d ey = area.ExtentAlong(Eigen::Vector2d::UnitY());
  std::uniform_real_distribution<double> x(ex[0], ex[1]);
  std::uniform_real_distribution<double> y(ey[0], ey[1]);
  int sampled = 0;
  while (sampled < 5000) {
    const Eigen::Vector2d p(x(rng), y(rng));
    if (!area.Contains(p)) continue;
    ++sampled;
    ASSERT_LE(pattern.path().HorizontalDistance_m(p), 0.5 * pattern.lane_spacing_m() + 1e-9)
        << "point (" << p.x() << ", " << p.y() << ") is not covered";
  }
  // Corners are the hardest points; check them too.
  for (const auto& c : area.corners_W()) {
    EXPECT_LE(pattern.path().HorizontalDistance_m(c), 0.5 * pattern.lane_spacing_m() + 1e-9);
  }
}

TEST(LawnmowerPattern, MbzircSearchAreaHasThreeLanesAndKnownLength) {
  // given the 90 m x 30 m search area and a 12.73 m lane spacing (10 m range, 90 deg, 10%)
  const ConvexPolygon area = ConvexPolygon::Box({5, 5}, {95, 35});
  LawnmowerPattern::Params params;
  params.lane_spacing_m = 12.73;
  params.altitude_m = 4.0;
  // when
  const LawnmowerPattern pattern(area, params);
  // then ceil(30 / 12.73) = 3 lanes, 10 m apart along the 90 m edges: 3 * 90 + 2 * 10 m
  EXPECT_EQ(pattern.lane_count(), 3);
  EXPECT_NEAR(pattern.lane_spacing_m(), 10.0, 1e-9);
  EXPECT_NEAR(pattern.path().Length_m(), 290.0, 1e-9);
  ASSERT_EQ(pattern.path().p_W.size(), 6u);
  EXPECT_NEAR((pattern.path().p_W[0] - Eigen::Vector3d(5, 10, 4)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((pattern.path().p_W[1] - Eigen::Vector3d(95, 10, 4)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((pattern.path().p_W[2] - Eigen::Vector3d(95, 20, 4)).norm(), 0.0, 1e-9);
  ExpectCoveredWithinHalfALane(area, pattern, 1);
}

TEST(LawnmowerPattern, CoversSlantedPolygonsInAnyDirection) {
  const ConvexPolygon hexagon({{0, 0}, {30, -5}, {55, 10}, {50, 30}, {20, 38}, {-5, 15}});
  const ConvexPolygon triangle({{0, 0}, {40, 3}, {10, 25}});
  for (const ConvexPolygon& area : {hexagon, triangle}) {
    for (double direction_deg : {0.0, 17.0, 90.0, 133.0}) {
      LawnmowerPattern::Params params;
      params.lane_spacing_m = 7.0;
      params.lane_direction_rad = direction_deg * std::numbers::pi / 180.0;
      const LawnmowerPattern pattern(area, params);
      EXPECT_LE(pattern.lane_spacing_m(), 7.0 + 1e-12);
      ExpectCoveredWithinHalfALane(area, pattern, 7);
    }
  }
}

TEST(LawnmowerPattern, FlyAreaPullsLaneEndsBackInside) {
  // given lanes at 30 degrees over a hexagon, whose strip ends stand well outside it
  const ConvexPolygon hexagon({{0, 0}, {30, -5}, {55, 10}, {50, 30}, {20, 38}, {-5, 15}});
  LawnmowerPattern::Params params;
  params.lane_spacing_m = 10.0;
  params.lane_direction_rad = std::numbers::pi / 6;
  const LawnmowerPattern unclipped(hexagon, params);
  double worst_m = 0.0;
  for (const auto& p : unclipped.path().p_W) {
    worst_m = std::min(worst_m, hexagon.SignedDistance_m(p.head<2>()));
  }
  EXPECT_LT(worst_m, -1.0);
  // when the fly area is the hexagon itself
  params.fly_area = hexagon;
  const LawnmowerPattern clipped(hexagon, params);
  // then every waypoint is inside it
  for (const auto& p : clipped.path().p_W)
    EXPECT_TRUE(hexagon.Contains(p.head<2>(), 1e-9));
  EXPECT_EQ(clipped.lane_count(), unclipped.lane_count());
}

TEST(LawnmowerPattern, StartsAtTheLaneEndNearestTheVehicle) {
  const ConvexPolygon area = ConvexPolygon::Box({0, 0}, {90, 30});
  LawnmowerPattern::Params params;
  params.lane_spacing_m = 10.0;
  params.p_W_start = Eigen::Vector2d(100, 40);
  const LawnmowerPattern pattern(area, params);
  EXPECT_NEAR((pattern.path().p_W.front().head<2>() - Eigen::Vector2d(90, 25)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(pattern.path().Length_m(), 290.0, 1e-9);
}

TEST(LawnmowerPattern, NarrowAreaIsOneLaneDownTheMiddle) {
  const ConvexPolygon strip = ConvexPolygon::Box({0, 0}, {50, 4});
  LawnmowerPattern::Params params;
  params.lane_spacing_m = 10.0;
  const LawnmowerPattern pattern(strip, params);
  EXPECT_EQ(pattern.lane_count(), 1);
  EXPECT_NEAR(pattern.path().p_W[0].y(), 2.0, 1e-9);
}

TEST(LawnmowerPattern, RejectsZeroOrNaNLaneSpacing) {
  const ConvexPolygon area = ConvexPolygon::Box({0, 0}, {90, 30});
  LawnmowerPattern::Params params;
  params.lane_spacing_m = 0.0;
  EXPECT_THROW(LawnmowerPattern(area, params), std::invalid_argument);
  params.lane_spacing_m = std::nan("");
  EXPECT_THROW(LawnmowerPattern(area, params), std::invalid_argument);
  params.lane_spacing_m = 5.0;
  params.altitude_m = std::nan("");
  EXPECT_THROW(LawnmowerPattern(area, params), std::invalid_argument);
}

}  // namespace
}  // namespace talon::control
