// The loop's smallest distances between agents (the critical ratios' denominators,
// sandbox/src/simulation.cpp check_distances): the pairs near the running minimum kept in a list
// between rebuilds (a Verlet list), exact.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "stringnet/controllers/spatial_grid.hpp"
#include "stringnet/model/observation.hpp"

namespace stringnet {

/// The smallest ‖p − q‖² below `below` over p in `a` and q in `b` (pairs i < j when `same`), or
/// `below` when there is none: each p looks only at the points of b within √m of it, m the
/// smallest found so far. Non-finite positions are left out (their distances are infinite or NaN,
/// which never lowers a minimum). A minimum does not depend on the order of the candidates, so
/// they are taken unsorted.
double closest2(const std::vector<AgentState>& a, const std::vector<AgentState>& b, bool same,
                double below, SpatialGrid& grid);

/// closest2 over the ticks of a run, for one pair of teams: update() returns what closest2 would
/// (the same minimum, exactly), from a list of the pairs that were within ρ = √below + s (s the
/// skin) when it was built. A pair left out was farther than ρ apart then; while every point has
/// moved less than D_a (team a) and D_b since, it is farther than ρ − D_a − D_b, which is above
/// √below as long as D_a + D_b < s and below has not risen, so it cannot lower the minimum. The
/// list is rebuilt when the points have moved that far, when a point's finiteness or a team's
/// size changes or below rises (a loop's running minimum never does), and it is not kept when it
/// would hold more than kPairsPerPoint pairs per point (then closest2 runs, and the list is tried
/// again once the minimum has fallen to a quarter).
class ClosestPairs {
 public:
  static constexpr std::size_t kPairsPerPoint = 16;
  /// s [m] > 0: larger keeps a list longer and makes it longer.
  explicit ClosestPairs(double skin = 1.0) : skin_(skin) {}
  double update(const std::vector<AgentState>& a, const std::vector<AgentState>& b, bool same,
                double below);
  /// Whether the last update() read the list (for the tests).
  bool listed() const { return listed_; }

 private:
  /// The largest distance any point of `team` has moved from `ref` (∞ when a point's finiteness
  /// changed or the sizes differ), and the largest magnitude of a coordinate in `big`.
  static double moved(const std::vector<AgentState>& team, const std::vector<Vec2>& ref,
                      double& big);
  /// Builds the list for `below` (false, and no list, when it is too long).
  bool build(const std::vector<AgentState>& a, const std::vector<AgentState>& b, bool same,
             double below);
  double skin_;
  bool valid_ = false, listed_ = false;
  double retry_below_ = 1e300;              // no list is tried while below is above this
  double built_below_ = 0.0;                // below at the build (a larger one needs a new list)
  std::vector<Vec2> ref_a_, ref_b_;         // the positions at the build (b's: of another team)
  std::vector<std::pair<int, int>> pairs_;  // (i in a, j in b) within ρ at the build
  SpatialGrid grid_;
};

}  // namespace stringnet
