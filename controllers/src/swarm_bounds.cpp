// Radius bounds of the multi-swarm layer [C20 §IV-A].
#include <cassert>
#include <cmath>
#include <numbers>

#include "stringnet/controllers/dbscan.hpp"

namespace stringnet {

double max_enclosable_radius(double max_string_length, int num_defenders) {
  assert(num_defenders >= 3);
  // ρ̄_ac = (R̄_s/2)·cot(π/N_d)
  return 0.5 * max_string_length / std::tan(std::numbers::pi / num_defenders);
}

double dbscan_eps(double max_string_length, int num_defenders, int num_attackers, int min_pts) {
  assert(num_attackers >= 2);
  // ε_nb = ρ̄_ac (m_pts − 1)/(N_a − 1): a cluster of N_a points with these parameters has radius
  // at most ε_nb (N_a − 1)/(m_pts − 1) = ρ̄_ac [C20 §IV-A]. (C20 Lemma 1 prints ⌊m_pts/2⌋ instead
  // of m_pts − 1; the text's form is used, see docs/method.md.)
  return max_enclosable_radius(max_string_length, num_defenders) * (min_pts - 1) /
         (num_attackers - 1);
}

double swarm_radius_bound(double max_string_length, int num_defenders, int swarm_size,
                          int num_attackers) {
  assert(num_attackers >= 2);
  // ρ̄_ac,k = (R̄_s/2)·cot(π/N_d)·(|A_k| − 1)/(N_a − 1) [C20 §IV-A]
  return max_enclosable_radius(max_string_length, num_defenders) * (swarm_size - 1) /
         (num_attackers - 1);
}

}  // namespace stringnet
