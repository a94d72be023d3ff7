#include "control/team/arena_partition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

namespace talon::control {
namespace {

// A slanted arena: a parallelogram spanned by (80, 20) and (20, 40), area 80*40 - 20*20.
ConvexPolygon Parallelogram() {
  return ConvexPolygon({{0, 0}, {80, 20}, {100, 60}, {20, 40}});
}
constexpr double kParallelogramArea_m2 = 2800.0;

// Points spread over area, drawn from its bounding box with a fixed seed.
std::vector<Eigen::Vector2d> SamplesIn(const ConvexPolygon& area, int count, unsigned seed) {
  const Eigen::Vector2d x = area.ExtentAlong(Eigen::Vector2d::UnitX());
  const Eigen::Vector2d y = area.ExtentAlong(Eigen::Vector2d::UnitY());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(x[0], x[1]);
  std::uniform_real_distribution<double> uy(y[0], y[1]);
  std::vector<Eigen::Vector2d> samples;
  while (static_cast<int>(samples.size()) < count) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    if (area.SignedDistance_m(p) > 1e-6) samples.push_back(p);
  }
  return samples;
}

// Cells tile the area: their areas add up to it, and every sample lies in one cell, strictly
// inside at most one (a sample on a shared edge is in two up to rounding).
void ExpectTiles(const ConvexPolygon& area, const std::vector<std::optional<ConvexPolygon>>& cells,
                 int samples = 2000) {
  double total_m2 = 0.0;
  for (const auto& cell : cells)
    total_m2 += cell ? cell->Area_m2() : 0.0;
  EXPECT_NEAR(total_m2, area.Area_m2(), 1e-9 * area.Area_m2());
  for (const Eigen::Vector2d& p : SamplesIn(area, samples, 7)) {
    int containing = 0;
    int strictly_inside = 0;
    for (const auto& cell : cells) {
      if (!cell) continue;
      containing += cell->Contains(p, 1e-9) ? 1 : 0;
      strictly_inside += cell->SignedDistance_m(p) > 1e-9 ? 1 : 0;
    }
    EXPECT_GE(containing, 1) << "(" << p.x() << ", " << p.y() << ") is in no cell";
    EXPECT_LE(strictly_inside, 1) << "(" << p.x() << ", " << p.y() << ") is in two cells";
  }
}

TEST(ArenaPartition, VoronoiOfTwoSitesSplitsAtThePerpendicularBisector) {
  // given sites 40 m apart on y = 20 in a 100 x 40 box
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {100, 40});
  // when split
  const auto cells = VoronoiCells(box, {{20, 20}, {60, 20}});
  // then the boundary is x = 40: 40 x 40 on the left, 60 x 40 on the right
  ASSERT_EQ(cells.size(), 2u);
  ASSERT_TRUE(cells[0] && cells[1]);
  EXPECT_NEAR(cells[0]->Area_m2(), 1600.0, 1e-9);
  EXPECT_NEAR(cells[1]->Area_m2(), 2400.0, 1e-9);
  EXPECT_NEAR(cells[0]->ExtentAlong(Eigen::Vector2d::UnitX())[1], 40.0, 1e-12);
  EXPECT_NEAR(cells[1]->ExtentAlong(Eigen::Vector2d::UnitX())[0], 40.0, 1e-12);
  EXPECT_NEAR((cells[0]->Centroid_W() - Eigen::Vector2d(20, 20)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((cells[1]->Centroid_W() - Eigen::Vector2d(70, 20)).norm(), 0.0, 1e-9);
}

TEST(ArenaPartition, DiagonalBisectorCutsTheSquareInTwoTriangles) {
  // given sites mirrored across the diagonal y = x of a 10 m square
  const ConvexPolygon square = ConvexPolygon::Box({0, 0}, {10, 10});
  const auto cells = VoronoiCells(square, {{8, 2}, {2, 8}});
  // then each gets the triangle on its side, centroid at the mean of the corners
  ASSERT_TRUE(cells[0] && cells[1]);
  EXPECT_NEAR(cells[0]->Area_m2(), 50.0, 1e-9);
  EXPECT_NEAR((cells[0]->Centroid_W() - Eigen::Vector2d(20.0 / 3, 10.0 / 3)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((cells[1]->Centroid_W() - Eigen::Vector2d(10.0 / 3, 20.0 / 3)).norm(), 0.0, 1e-9);
}

TEST(ArenaPartition, HeavierWeightShiftsTheBisectorTowardTheLighterSite) {
  // given sites 40 m apart with w_0 - w_1 = 100 m^2
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {100, 40});
  const auto cells = PowerCells(box, {PowerSite{{20, 20}, 100.0}, PowerSite{{60, 20}, 0.0}});
  // then the boundary moves from x = 40 toward site 1 by (w_0 - w_1) / (2 |p_0 - p_1|) = 1.25
  ASSERT_TRUE(cells[0] && cells[1]);
  EXPECT_NEAR(cells[0]->ExtentAlong(Eigen::Vector2d::UnitX())[1], 41.25, 1e-12);
  EXPECT_NEAR(cells[1]->ExtentAlong(Eigen::Vector2d::UnitX())[0], 41.25, 1e-12);
  EXPECT_NEAR(cells[0]->Area_m2(), 41.25 * 40.0, 1e-9);
}

TEST(ArenaPartition, ShiftOnASlantedPairIsAlongTheLineBetweenThem) {
  // given sites (0, 0) and (30, 40), d = 50, in a large box; w_1 - w_0 = 500 m^2
  const ConvexPolygon box = ConvexPolygon::Box({-100, -100}, {100, 100});
  const auto cells = PowerCells(box, {PowerSite{{0, 0}, 0.0}, PowerSite{{30, 40}, 500.0}});
  // then the boundary is the line n . x = 25 - 500 / 100 = 20 with n = (0.6, 0.8):
  // site 0's cell reaches exactly 20 along n
  ASSERT_TRUE(cells[0] && cells[1]);
  const Eigen::Vector2d n(0.6, 0.8);
  EXPECT_NEAR(cells[0]->ExtentAlong(n)[1], 20.0, 1e-9);
  EXPECT_NEAR(cells[1]->ExtentAlong(n)[0], 20.0, 1e-9);
}

TEST(ArenaPartition, CellsTileTheArea) {
  const ConvexPolygon area = Parallelogram();
  const std::vector<Eigen::Vector2d> sites_W = {{10, 5},  {50, 20}, {70, 50}, {30, 35},
                                                {60, 30}, {90, 55}, {40, 15}};
  ExpectTiles(area, VoronoiCells(area, sites_W));
  std::vector<PowerSite> sites;
  for (size_t i = 0; i < sites_W.size(); ++i) {
    sites.push_back(PowerSite{sites_W[i], 40.0 * static_cast<double>(i)});
  }
  ExpectTiles(area, PowerCells(area, sites));
}

TEST(ArenaPartition, LaterOfTwoCoincidentSitesGetsNothing) {
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {100, 40});
  const auto cells = VoronoiCells(box, {{20, 20}, {70, 20}, {20, 20}});
  ASSERT_EQ(cells.size(), 3u);
  ASSERT_TRUE(cells[0] && cells[1]);
  EXPECT_FALSE(cells[2].has_value());
  EXPECT_NEAR(cells[0]->Area_m2(), 45.0 * 40.0, 1e-9);  // Bisector of 20 and 70 is x = 45.
  ExpectTiles(box, cells);
}

TEST(ArenaPartition, HeavierOfTwoCoincidentSitesTakesTheirCell) {
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {100, 40});
  const auto cells = PowerCells(box, {PowerSite{{20, 20}, 0.0}, PowerSite{{20, 20}, 1.0}});
  EXPECT_FALSE(cells[0].has_value());
  ASSERT_TRUE(cells[1].has_value());
  EXPECT_NEAR(cells[1]->Area_m2(), 4000.0, 1e-9);
}

TEST(ArenaPartition, DominatedSiteHasAnEmptyCell) {
  // given w_0 - w_1 = 2 d * 100: the bisector is pushed 100 m past site 1, out of the box
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {100, 40});
  const auto cells = PowerCells(box, {PowerSite{{20, 20}, 8000.0}, PowerSite{{60, 20}, 0.0}});
  ASSERT_TRUE(cells[0].has_value());
  EXPECT_FALSE(cells[1].has_value());
  EXPECT_NEAR(cells[0]->Area_m2(), 4000.0, 1e-9);
}

TEST(ArenaPartition, PowerCellsRejectNoSitesAndNonFiniteSites) {
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {10, 10});
  EXPECT_THROW(PowerCells(box, {}), std::invalid_argument);
  EXPECT_THROW(VoronoiCells(box, {{1, 1}, {std::nan(""), 2}}), std::invalid_argument);
  EXPECT_THROW(PowerCells(box, {PowerSite{{1, 1}, std::numeric_limits<double>::infinity()}}),
               std::invalid_argument);
}

void ExpectEqualAreas(const ConvexPolygon& area, const std::vector<Eigen::Vector2d>& sites_W,
                      double tolerance) {
  const std::vector<ConvexPolygon> cells = EqualAreaCells(area, sites_W, tolerance);
  ASSERT_EQ(cells.size(), sites_W.size());
  const double mean_m2 = area.Area_m2() / static_cast<double>(sites_W.size());
  double total_m2 = 0.0;
  for (size_t i = 0; i < cells.size(); ++i) {
    EXPECT_LE(std::abs(cells[i].Area_m2() - mean_m2), tolerance * mean_m2)
        << sites_W.size() << " sites, cell " << i << " has " << cells[i].Area_m2() << " m^2";
    total_m2 += cells[i].Area_m2();
  }
  EXPECT_NEAR(total_m2, area.Area_m2(), 1e-9 * area.Area_m2());
  std::vector<std::optional<ConvexPolygon>> optional_cells(cells.begin(), cells.end());
  ExpectTiles(area, optional_cells, 300);
}

TEST(ArenaPartition, EqualAreaCellsEqualiseAnUnevenLayoutInABox) {
  // given sites crowded into one corner of a 100 x 40 box, whose Voronoi cells are far apart
  // in area (the last one gets most of the box)
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {100, 40});
  const std::vector<Eigen::Vector2d> crowded = {{2, 2},  {6, 3},  {3, 8},   {10, 10},
                                                {12, 4}, {5, 14}, {16, 12}, {20, 20}};
  for (size_t count = 1; count <= crowded.size(); ++count) {
    ExpectEqualAreas(box, {crowded.begin(), crowded.begin() + static_cast<long>(count)}, 0.01);
  }
}

TEST(ArenaPartition, EqualAreaCellsEqualiseInASlantedPolygon) {
  const ConvexPolygon area = Parallelogram();
  for (int count = 1; count <= 8; ++count) {
    ExpectEqualAreas(area, SamplesIn(area, count, static_cast<unsigned>(count)), 0.01);
  }
  // and a tighter tolerance is met too
  ExpectEqualAreas(area, SamplesIn(area, 6, 11), 1e-6);
}

TEST(ArenaPartition, EqualAreaCellsGiveASiteOutsideTheAreaItsShare) {
  // given a site far outside the box, whose Voronoi cell is empty
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {100, 40});
  const std::vector<Eigen::Vector2d> sites_W = {{10, 20}, {30, 20}, {-300, 20}};
  ASSERT_FALSE(VoronoiCells(box, sites_W)[2].has_value());
  ExpectEqualAreas(box, sites_W, 0.01);
}

TEST(ArenaPartition, EqualAreaCellsReturnTheBestFoundWhenOutOfIterations) {
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {100, 40});
  // given no iterations, the Voronoi cells come back as they are
  const auto cells = EqualAreaCells(box, {{20, 20}, {60, 20}}, 0.01, 0);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_NEAR(cells[0].Area_m2(), 1600.0, 1e-9);
}

TEST(ArenaPartition, EqualAreaCellsRejectCoincidentSitesAndBadTolerance) {
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {100, 40});
  EXPECT_THROW(EqualAreaCells(box, {{1, 1}, {5, 5}, {1, 1}}), std::invalid_argument);
  EXPECT_THROW(EqualAreaCells(box, {}), std::invalid_argument);
  EXPECT_THROW(EqualAreaCells(box, {{1, 1}}, 0.0), std::invalid_argument);
  EXPECT_THROW(EqualAreaCells(box, {{1, 1}}, 0.01, -1), std::invalid_argument);
}

TEST(ArenaPartition, StripSitesAreTheStripCentroidsAcrossTheLanes) {
  // given a 90 x 30 box with lanes along x: three strips 10 m wide, stacked along +y
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {90, 30});
  const auto sites = StripSites(box, {1, 0}, 3);
  ASSERT_EQ(sites.size(), 3u);
  EXPECT_NEAR((sites[0] - Eigen::Vector2d(45, 5)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((sites[1] - Eigen::Vector2d(45, 15)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((sites[2] - Eigen::Vector2d(45, 25)).norm(), 0.0, 1e-9);
  // and their Voronoi cells are the strips themselves
  const auto cells = VoronoiCells(box, sites);
  for (size_t k = 0; k < cells.size(); ++k) {
    ASSERT_TRUE(cells[k]);
    EXPECT_NEAR(cells[k]->Area_m2(), 900.0, 1e-9);
    const Eigen::Vector2d y = cells[k]->ExtentAlong(Eigen::Vector2d::UnitY());
    EXPECT_NEAR(y[0], 10.0 * static_cast<double>(k), 1e-9);
    EXPECT_NEAR(y[1], 10.0 * static_cast<double>(k + 1), 1e-9);
  }
}

TEST(ArenaPartition, StripSitesFollowTheLeftNormalOfTheLaneDirection) {
  // given lanes along +y (any length): the normal is -x, so the strips run from east to west
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {90, 30});
  const auto sites = StripSites(box, {0, 2.5}, 3);
  ASSERT_EQ(sites.size(), 3u);
  EXPECT_NEAR((sites[0] - Eigen::Vector2d(75, 15)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((sites[1] - Eigen::Vector2d(45, 15)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((sites[2] - Eigen::Vector2d(15, 15)).norm(), 0.0, 1e-9);
}

TEST(ArenaPartition, OneStripIsTheAreaCentroid) {
  const ConvexPolygon area = Parallelogram();
  const auto sites = StripSites(area, {1, 0}, 1);
  ASSERT_EQ(sites.size(), 1u);
  EXPECT_NEAR((sites[0] - Eigen::Vector2d(50, 30)).norm(), 0.0, 1e-9);
}

TEST(ArenaPartition, StripSitesRejectNoStripsAndNoDirection) {
  const ConvexPolygon box = ConvexPolygon::Box({0, 0}, {90, 30});
  EXPECT_THROW(StripSites(box, {1, 0}, 0), std::invalid_argument);
  EXPECT_THROW(StripSites(box, {0, 0}, 2), std::invalid_argument);
}

TEST(ArenaPartition, AssignSitesFindsTheHandComputedMinimum) {
  // given vehicles at three corners and a site one metre from each
  const std::vector<Eigen::Vector2d> vehicles = {{0, 0}, {4, 0}, {0, 4}};
  const std::vector<Eigen::Vector2d> sites = {{4, 1}, {1, 4}, {1, 0}};
  // then each takes the near one: total 3 m^2, any other choice costs more than 9
  EXPECT_EQ(AssignSites(vehicles, sites), (std::vector<int>{2, 0, 1}));
}

TEST(ArenaPartition, AssignSitesBeatsNearestFirstWhenThatIsWorse) {
  // given vehicles at x = 0 and x = 3, sites at x = 2 and x = 5 (squared costs 4, 25 / 1, 4):
  // nearest-first takes vehicle 1 -> site 0 (1) and leaves 25: total 26; the minimum is 4 + 4
  const std::vector<Eigen::Vector2d> vehicles = {{0, 0}, {3, 0}};
  const std::vector<Eigen::Vector2d> sites = {{2, 0}, {5, 0}};
  EXPECT_EQ(AssignSites(vehicles, sites), (std::vector<int>{0, 1}));
}

TEST(ArenaPartition, AssignSitesIsGreedyBeyondEightAndStillObvious) {
  // given nine vehicles each 0.1 m from one site, sites listed in reverse
  std::vector<Eigen::Vector2d> vehicles;
  std::vector<Eigen::Vector2d> sites;
  for (int i = 0; i < 9; ++i)
    vehicles.emplace_back(10.0 * i, 0.0);
  for (int i = 8; i >= 0; --i)
    sites.emplace_back(10.0 * i, 0.1);
  const auto assignment = AssignSites(vehicles, sites);
  for (int i = 0; i < 9; ++i)
    EXPECT_EQ(assignment[static_cast<size_t>(i)], 8 - i);
}

TEST(ArenaPartition, AssignSitesRejectsMismatchedCounts) {
  EXPECT_THROW(AssignSites({{0, 0}, {1, 1}}, {{0, 0}}), std::invalid_argument);
  EXPECT_TRUE(AssignSites({}, {}).empty());
}

}  // namespace
}  // namespace talon::control
