#include "control/team/coverage_grid.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace talon::control {
namespace {

TEST(CoverageGridTest, NothingIsCoveredAtFirst) {
  const ConvexPolygon area = ConvexPolygon::Box({0, 0}, {20, 10});
  const CoverageGrid grid(area, 1.0, 2.0);
  EXPECT_DOUBLE_EQ(grid.CoveredFraction(area), 0.0);
  EXPECT_EQ(grid.UncoveredCentres(area).size(), 200u);
}

TEST(CoverageGridTest, ALaneFlownCoversItsSwathOnly) {
  // A track along y = 5 seen 2.4 m to each side covers the band 2.6 <= y <= 7.4: cell centres
  // at y = 3.5 .. 6.5 (four rows of ten) of the 10 m wide box.
  const ConvexPolygon area = ConvexPolygon::Box({0, 0}, {10, 10});
  CoverageGrid grid(area, 1.0, 2.4);
  for (double x = 0.0; x <= 10.0; x += 0.1)
    grid.MarkSeenFrom({x, 5.0});
  EXPECT_NEAR(grid.CoveredFraction(area), 0.4, 1e-12);
}

TEST(CoverageGridTest, UncoveredHullIsTheUnsweptPartWholeCells) {
  // The lower half of a 40 x 20 box swept: the hull of what is left is the upper half.
  const ConvexPolygon area = ConvexPolygon::Box({0, 0}, {40, 20});
  CoverageGrid grid(area, 2.0, 5.0);
  for (double y = 0.0; y <= 5.0; y += 1.0) {
    for (double x = 0.0; x <= 40.0; x += 0.5)
      grid.MarkSeenFrom({x, y});
  }
  const std::optional<ConvexPolygon> hull = grid.UncoveredHull(area, 1.0);
  ASSERT_TRUE(hull.has_value());
  // Covered: centres within 5 m of y <= 5, i.e. y <= 10 (centres 1, 3, ..., 9). Left: y >= 10.
  EXPECT_NEAR(hull->Area_m2(), 40.0 * 10.0, 1e-9);
  EXPECT_TRUE(hull->Contains({20.0, 15.0}));
  EXPECT_FALSE(hull->Contains({20.0, 9.0}));
}

TEST(CoverageGridTest, AllSweptLeavesNoHull) {
  const ConvexPolygon area = ConvexPolygon::Box({0, 0}, {10, 10});
  CoverageGrid grid(area, 1.0, 20.0);
  grid.MarkSeenFrom({5, 5});
  EXPECT_FALSE(grid.UncoveredHull(area, 1.0).has_value());
  EXPECT_DOUBLE_EQ(grid.CoveredFraction(area), 1.0);
}

TEST(CoverageGridTest, RejectsNonPositiveSizes) {
  const ConvexPolygon area = ConvexPolygon::Box({0, 0}, {10, 10});
  EXPECT_THROW(CoverageGrid(area, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(CoverageGrid(area, 1.0, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace talon::control
