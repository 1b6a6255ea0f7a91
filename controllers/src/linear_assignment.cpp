// The Hungarian method (linear_assignment.hpp): shortest augmenting paths with row and column
// potentials (Kuhn–Munkres in the Jonker–Volgenant form). After each row the potentials are dual
// feasible and tight on the matching, so the final matching is optimal.
#include "stringnet/controllers/linear_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stringnet {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
}  // namespace

HungarianState::HungarianState(int n)
    : n_(n),
      u_(n + 1, 0.0),
      v_(n + 1, 0.0),
      minv_(n + 1, inf),
      row_of_col_(n + 1, 0),
      col_of_row_(n + 1, 0),
      way_(n + 1, 0),
      used_(n + 1, 0) {}

void HungarianState::add_row(const std::vector<double>& cost, int row) {
  const int n = n_;
  std::vector<int>& p = row_of_col_;
  p[0] = row + 1;
  int j0 = 0;
  std::fill(minv_.begin(), minv_.end(), inf);
  std::fill(used_.begin(), used_.end(), 0);
  do {
    used_[j0] = 1;
    const int i0 = p[j0];
    const double* c = cost.data() + static_cast<std::size_t>(i0 - 1) * n;
    double delta = inf;
    int j1 = 0;
    for (int j = 1; j <= n; ++j) {
      if (used_[j]) continue;
      const double cur = c[j - 1] - u_[i0] - v_[j];
      if (cur < minv_[j]) {
        minv_[j] = cur;
        way_[j] = j0;
      }
      if (minv_[j] < delta) {
        delta = minv_[j];
        j1 = j;
      }
    }
    for (int j = 0; j <= n; ++j) {
      if (used_[j]) {
        u_[p[j]] += delta;
        v_[j] -= delta;
      } else {
        minv_[j] -= delta;
      }
    }
    j0 = j1;
  } while (p[j0] != 0);
  do {
    const int j1 = way_[j0];
    p[j0] = p[j1];
    col_of_row_[p[j0]] = j0;
    j0 = j1;
  } while (j0 != 0);
}

void HungarianState::release_row(int row) {
  int& col = col_of_row_[row + 1];
  row_of_col_[col] = 0;
  col = 0;
}

std::vector<int> HungarianState::col_of_row() const {
  std::vector<int> out(n_);
  for (int i = 0; i < n_; ++i) out[i] = col_of_row_[i + 1] - 1;
  return out;
}

std::vector<double> finite_costs(const std::vector<std::vector<double>>& cost) {
  const std::size_t n = cost.size();
  double finite_max = 0.0;
  for (const auto& row : cost)
    for (double c : row)
      if (std::isfinite(c)) finite_max = std::max(finite_max, std::abs(c));
  const double big = (finite_max + 1.0) * static_cast<double>(n + 1);
  std::vector<double> out;
  out.reserve(n * n);
  for (const auto& row : cost)
    for (double c : row) out.push_back(std::isfinite(c) ? c : big);
  return out;
}

std::vector<int> hungarian(const std::vector<std::vector<double>>& cost) {
  const int n = static_cast<int>(cost.size());
  const std::vector<double> c = finite_costs(cost);
  HungarianState state(n);
  for (int i = 0; i < n; ++i) state.add_row(c, i);
  return state.col_of_row();
}

}  // namespace stringnet
