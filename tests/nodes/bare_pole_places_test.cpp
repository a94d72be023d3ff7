// Where a popped balloon's pole may stand (nodes/mission/bare_pole_places.cpp): the geometry
// of a pole that leaned in the wind and springs upright over its base.
#include "nodes/mission/bare_pole_places.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace talon::nodes {
namespace {

TEST(BarePolePlaces, WithoutAWindDirectionOnlyWhereTheBalloonWasSeen) {
  const auto places = BarePolePlaces({30.0, 10.0}, 3.0, std::nullopt, 0.75, 2.25);
  ASSERT_EQ(places.size(), 1u);
  EXPECT_EQ(places[0].p_W, Eigen::Vector2d(30.0, 10.0));
  EXPECT_DOUBLE_EQ(places[0].top_z_m, 3.0);
}

TEST(BarePolePlaces, UpwindEachPlaceIsAsTallAsTheLeaningPoleStandsUprightThere) {
  // given a balloon's top seen 2.75 m up, the wind blowing toward -y
  const auto places = BarePolePlaces({30.0, 10.0}, 2.75, Eigen::Vector2d(0.0, -1.0), 0.75, 2.25);
  // then the places run upwind (+y) every 0.75 m to 2.25 m, and a pole whose base is d upwind
  // reached the seen top along its length: sqrt(2.75^2 + d^2) tall once upright (at 2.25 m,
  // 3.55 m: taller than the vehicle's 3.5 m search height would clear with no margin)
  ASSERT_EQ(places.size(), 4u);
  for (int k = 1; k < 4; ++k) {
    const double d_m = 0.75 * k;
    EXPECT_NEAR(places[k].p_W.x(), 30.0, 1e-12);
    EXPECT_NEAR(places[k].p_W.y(), 10.0 + d_m, 1e-12);
    EXPECT_NEAR(places[k].top_z_m, std::sqrt(2.75 * 2.75 + d_m * d_m), 1e-12);
  }
  EXPECT_NEAR(places[3].top_z_m, 3.553, 1e-3);
}

}  // namespace
}  // namespace talon::nodes
