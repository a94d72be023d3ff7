#include "perception/tracking/hungarian_solver.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace talon::perception {
namespace {

// Rows <= columns. Potentials u (rows) and v (columns), 1-based with a virtual column 0,
// after the classic e-maxx formulation; each row is added by one Dijkstra-like search
// for the shortest augmenting path in reduced costs.
std::vector<int> SolveWide(const Eigen::MatrixXd& cost) {
  const int n = static_cast<int>(cost.rows());
  const int m = static_cast<int>(cost.cols());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0), min_to(m + 1);
  std::vector<int> row_of(m + 1, 0), way(m + 1, 0);
  std::vector<char> used(m + 1);
  for (int row = 1; row <= n; ++row) {
    row_of[0] = row;
    int col0 = 0;
    std::fill(min_to.begin(), min_to.end(), kInf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[col0] = 1;
      const int row0 = row_of[col0];
      double delta = kInf;
      int col1 = 0;
      for (int col = 1; col <= m; ++col) {
        if (used[col]) continue;
        const double reduced = cost(row0 - 1, col - 1) - u[row0] - v[col];
        if (reduced < min_to[col]) {
          min_to[col] = reduced;
          way[col] = col0;
        }
        if (min_to[col] < delta) {
          delta = min_to[col];
          col1 = col;
        }
      }
      for (int col = 0; col <= m; ++col) {
        if (used[col]) {
          u[row_of[col]] += delta;
          v[col] -= delta;
        } else {
          min_to[col] -= delta;
        }
      }
      col0 = col1;
    } while (row_of[col0] != 0);
    do {
      const int col1 = way[col0];
      row_of[col0] = row_of[col1];
      col0 = col1;
    } while (col0 != 0);
  }
  std::vector<int> row_to_col(n, -1);
  for (int col = 1; col <= m; ++col) {
    if (row_of[col] != 0) row_to_col[row_of[col] - 1] = col - 1;
  }
  return row_to_col;
}

}  // namespace

Assignment SolveAssignment(const Eigen::MatrixXd& cost) {
  Assignment result;
  if (!cost.allFinite()) {
    throw std::invalid_argument(
        "SolveAssignment: costs must be finite; give gated pairs a large finite cost");
  }
  const int rows = static_cast<int>(cost.rows());
  const int cols = static_cast<int>(cost.cols());
  result.row_to_col.assign(rows, -1);
  if (rows == 0 || cols == 0) return result;
  if (rows <= cols) {
    result.row_to_col = SolveWide(cost);
  } else {
    const std::vector<int> col_to_row = SolveWide(cost.transpose());
    for (int col = 0; col < cols; ++col)
      result.row_to_col[col_to_row[col]] = col;
  }
  for (int row = 0; row < rows; ++row) {
    if (result.row_to_col[row] >= 0) result.total_cost += cost(row, result.row_to_col[row]);
  }
  return result;
}

}  // namespace talon::perception
