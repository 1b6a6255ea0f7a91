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

std::vector<int> hungarian(const std::vector<std::vector<double>>& cost_in) {
  const int n = static_cast<int>(cost_in.size());
  if (n == 0) return {};
  // Forbidden (+∞) pairs become a finite cost larger than any finite assignment.
  double finite_max = 0.0;
  for (const auto& row : cost_in)
    for (double c : row)
      if (std::isfinite(c)) finite_max = std::max(finite_max, std::abs(c));
  const double big = (finite_max + 1.0) * (n + 1);
  auto cost = [&](int i, int j) {
    const double c = cost_in[i][j];
    return std::isfinite(c) ? c : big;
  };
  // Shortest augmenting paths with row/column potentials u, v (1-based, column 0 is a sentinel).
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<bool> used(n + 1, false);
    do {
      used[j0] = true;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> col_of_row(n, -1);
  for (int j = 1; j <= n; ++j) col_of_row[p[j] - 1] = j - 1;
  return col_of_row;
}

}  // namespace stringnet
