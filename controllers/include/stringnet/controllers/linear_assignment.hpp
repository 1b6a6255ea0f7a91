#pragma once
// The linear assignment problem: one Hungarian method for the gathering's defender-to-slot
// assignment and the C2GAP's every-swarm-of-one case.
#include <vector>

namespace stringnet {

/// The Hungarian method (Kuhn–Munkres with potentials, in the Jonker–Volgenant shortest-path form)
/// on an n×n row-major matrix of finite costs c_ij. It holds the rows assigned so far and row and
/// column potentials u, v that are dual feasible on those rows (c_ij − u_i − v_j ≥ 0) and tight on
/// their assignment, so the assignment of the rows added is of minimum cost. `add_row` adds a row
/// by a shortest augmenting path (O(n²)). Costs may fall while rows are assigned: a row with an
/// entry whose reduced cost became negative is released and added again, which restores the optimum
/// without a solve from scratch (the other rows stay dual feasible).
class HungarianState {
 public:
  explicit HungarianState(int n);
  /// Assigns the unassigned row i.
  void add_row(const std::vector<double>& cost, int i);
  /// Unassigns row i (its column becomes free).
  void release_row(int i);
  /// c_ij − u_i − v_j, for an assigned row i.
  double reduced_cost(const std::vector<double>& cost, int i, int j) const {
    return cost[static_cast<std::size_t>(i) * n_ + j] - u_[i + 1] - v_[j + 1];
  }
  /// The column of every row (−1 when unassigned).
  std::vector<int> col_of_row() const;

 private:
  int n_;
  // 1-based rows and columns; column 0 is the sentinel of the augmenting path.
  std::vector<double> u_, v_, minv_;
  std::vector<int> row_of_col_, col_of_row_, way_;
  std::vector<char> used_;
};

/// The n×n costs row-major, each +∞ (a forbidden pair) replaced by (max |finite c| + 1)(n + 1),
/// more than any assignment of finite entries costs, so the minimum uses a forbidden pair only
/// when no finite perfect assignment exists.
std::vector<double> finite_costs(const std::vector<std::vector<double>>& cost);

/// Minimum-cost perfect assignment of an n×n cost matrix (HungarianState from scratch, O(n³)).
/// Returns col_of_row. Entries may be +∞ for forbidden pairs as long as a finite perfect
/// assignment exists.
std::vector<int> hungarian(const std::vector<std::vector<double>>& cost);

}  // namespace stringnet
