#pragma once
// Exact DBSCAN on x = [r; v] with the weighted metric d² = Δxᵀ diag(1, 1, φ, φ) Δx [C20 §IV-A].
//
// Grid-accelerated: since d ≥ ‖Δr‖, every ε-neighbour of a point lies in the 3×3 block of
// position cells of side ε around it, so a 2-D grid over positions gives exact candidate sets,
// filtered with the full 4-D metric. O(n) memory. Labels are deterministic: clusters are numbered
// 0, 1, ... in increasing order of their smallest member index; noise is -1. A border point
// (a non-core point within ε of a core point) joins the cluster of its lowest-index core
// neighbour, so the result does not depend on traversal order.
//
// The neighbourhood is closed: q ∈ N(p) when d(p, q) ≤ ε (Ester et al. 1996 and scikit-learn;
// C20 writes < ε, which differs only for pairs at exactly distance ε). ε must be positive with ε²
// finite; otherwise there is no neighbourhood and every point is noise (DbscanClusterer reports
// status `error`). Coordinates may be huge: cell indices are 64-bit and the cell side grows so
// that they cannot overflow.
#include <vector>

#include "stringnet/controllers/solver_status.hpp"
#include "stringnet/model/vec2.hpp"

namespace stringnet {

struct ClusterPoint {
  Vec2 r;  // position [m]
  Vec2 v;  // velocity [m/s] (zero for position-only clustering)
};

struct DbscanParams {
  double eps = 1.0;  // ε_nb: neighbourhood radius (a point is its own neighbour)
  int min_pts = 3;   // m_pts: a core point has at least this many neighbours (itself included)
  double phi = 0.0;  // φ: velocity weight in the metric
};

struct ClusterResult {
  std::vector<int> label;  // cluster per point, -1 = noise
  std::vector<bool> core;  // core point flag
  int num_clusters = 0;
};

/// Runs exact DBSCAN. Never fails on finite input; asserts finite input and φ ≥ 0.
/// n = 0 gives empty vectors and no cluster; m_pts ≤ 1 makes every point core.
ClusterResult dbscan(const std::vector<ClusterPoint>& points, const DbscanParams& params);

/// The Clusterer interface (docs/architecture.md).
class Clusterer {
 public:
  virtual ~Clusterer() = default;
  struct Outcome {
    SolveStatus status = SolveStatus::optimal;
    ClusterResult result;
  };
  virtual Outcome solve(const std::vector<ClusterPoint>& points, Budget budget) = 0;
};

class DbscanClusterer final : public Clusterer {
 public:
  explicit DbscanClusterer(DbscanParams p) : params_(p) {}
  Outcome solve(const std::vector<ClusterPoint>& points, Budget budget) override;

 private:
  DbscanParams params_;
};

/// ρ̄_ac = (R̄_s/2)·cot(π/N_d): inscribed radius of the largest Closed-StringNet of N_d defenders.
double max_enclosable_radius(double max_string_length, int num_defenders);
/// ε_nb = ρ̄_ac (m_pts − 1)/(N_a − 1) [C20 §IV-A].
double dbscan_eps(double max_string_length, int num_defenders, int num_attackers, int min_pts);
/// ρ̄_ac,k = ρ̄_ac (|A_k| − 1)/(N_a − 1): the radius bound that triggers re-clustering [C20 §IV-A].
double swarm_radius_bound(double max_string_length, int num_defenders, int swarm_size,
                          int num_attackers);

}  // namespace stringnet
