#include "perception/tracking/hungarian_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>

namespace talon::perception {
namespace {

// Minimum over all injective maps from the smaller side into the larger.
double BruteForceMinimum(const Eigen::MatrixXd& cost) {
  const bool wide = cost.rows() <= cost.cols();
  const Eigen::MatrixXd c = wide ? cost : Eigen::MatrixXd(cost.transpose());
  const int n = static_cast<int>(c.rows());
  const int m = static_cast<int>(c.cols());
  std::vector<int> cols(m);
  std::iota(cols.begin(), cols.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  // Every permutation of the columns; its first n entries are the assignment.
  do {
    double total = 0;
    for (int r = 0; r < n; ++r)
      total += c(r, cols[r]);
    best = std::min(best, total);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return best;
}

TEST(SolveAssignment, EqualsBruteForceOnRandomRectangularMatrices) {
  std::mt19937_64 rng(20200);
  std::uniform_int_distribution<int> size(1, 7);
  std::uniform_real_distribution<double> value(-5.0, 50.0);
  std::uniform_int_distribution<int> small(0, 3);
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = size(rng);
    const int cols = size(rng);
    Eigen::MatrixXd cost(rows, cols);
    // Every third matrix has small integer costs, full of ties.
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c)
        cost(r, c) = trial % 3 == 0 ? small(rng) : value(rng);
    }
    const Assignment assignment = SolveAssignment(cost);
    ASSERT_EQ(static_cast<int>(assignment.row_to_col.size()), rows);
    std::set<int> used;
    double total = 0;
    for (int r = 0; r < rows; ++r) {
      const int c = assignment.row_to_col[r];
      if (c < 0) continue;
      ASSERT_LT(c, cols);
      EXPECT_TRUE(used.insert(c).second) << "column " << c << " assigned twice";
      total += cost(r, c);
    }
    EXPECT_EQ(static_cast<int>(used.size()), std::min(rows, cols));
    EXPECT_NEAR(total, assignment.total_cost, 1e-9);
    EXPECT_NEAR(total, BruteForceMinimum(cost), 1e-9) << "trial " << trial << "\n" << cost;
  }
}

TEST(SolveAssignment, HandlesEmptyAndRejectsNonFiniteCosts) {
  EXPECT_TRUE(SolveAssignment(Eigen::MatrixXd(0, 3)).row_to_col.empty());
  const Assignment no_cols = SolveAssignment(Eigen::MatrixXd(2, 0));
  EXPECT_EQ(no_cols.row_to_col, std::vector<int>({-1, -1}));
  Eigen::MatrixXd cost = Eigen::MatrixXd::Ones(2, 2);
  cost(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(SolveAssignment(cost), std::invalid_argument);
}

TEST(SolveAssignment, PrefersTwoAdmissiblePairsOverOneCheapAndOneGated) {
  // Greedy would take (0,0)=1 and be left with the gated (1,1); the optimum is 2 + 3.
  const double gated = 1e6;
  Eigen::MatrixXd cost(2, 2);
  cost << 1, 2, 3, gated;
  const Assignment assignment = SolveAssignment(cost);
  EXPECT_EQ(assignment.row_to_col, std::vector<int>({1, 0}));
}

}  // namespace
}  // namespace talon::perception
