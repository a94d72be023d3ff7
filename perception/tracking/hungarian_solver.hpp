#pragma once

#include <Eigen/Core>
#include <vector>

namespace talon::perception {

/// Result of a linear assignment.
struct Assignment {
  /// row_to_col[r] is the column assigned to row r, or -1 when r is left unassigned
  /// (only when there are more rows than columns).
  std::vector<int> row_to_col;
  double total_cost = 0;
};

/// Minimum-cost assignment on a rectangular cost matrix (Hungarian algorithm, shortest
/// augmenting paths with potentials, O(n^2 m) for n = min(rows, cols)): every row is
/// assigned to a distinct column when rows <= cols, every column to a distinct row
/// otherwise. Costs are doubles and must be finite (callers gate pairs by giving them a
/// large finite cost and dropping them afterwards). An empty matrix gives an empty result.
/// Throws std::invalid_argument on a non-finite cost.
Assignment SolveAssignment(const Eigen::MatrixXd& cost);

}  // namespace talon::perception
