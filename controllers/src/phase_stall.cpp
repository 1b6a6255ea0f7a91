// Stall rule (ours): a seeking or enclosing group that makes no progress
// towards its swarm over herding.stall_window re-gathers in front of it, or encloses it from where
// it is when that line cannot be formed in time (renet). docs/method.md "Stall rule" gives the
// measure and the measured effect.
#include <vector>
#include "defender_common.hpp"
#include "stringnet/controllers/formations.hpp"

namespace stringnet {

double DefenderTeam::progress(const DefenderGroup& g, const TrackedSwarm& s,
                              const Observation& obs) const {
  const int n = static_cast<int>(g.members.size());
  if (g.phase == Phase::seeking) {
    Vec2 mean;
    for (int j : g.members) mean += obs.defenders[j].r;
    return distance(mean / static_cast<double>(n), s.center);
  }
  // Enclosing: how far the two ends are from their slots of the current stage (the net closes
  // when both are within b_d [C20 §III-3]).
  FormationFrame f;
  f.r = s.center;
  f.phi = g.phi_e;
  const FormationShape shape =
      g.enclose_stage == 1 ? FormationShape::semicircle : FormationShape::circle;
  return distance(obs.defenders[g.members.front()].r, formation_slot(shape, f, n, 0, g.rho_sn).r) +
         distance(obs.defenders[g.members.back()].r,
                  formation_slot(shape, f, n, n - 1, g.rho_sn).r);
}

void DefenderTeam::check_stall(DefenderGroup& g, const Observation& obs) {
  if (!(g.phase == Phase::seeking || g.phase == Phase::enclosing) || net_closed(g)) return;
  const TrackedSwarm* s = tracker_.find(g.swarm);
  if (!s || g.members.empty()) return;
  const double m = progress(g, *s, obs);
  // Progress: the measure improved by more than b_d on its best value since the phase (or the
  // enclosing stage) began.
  if (!g.progress_best || m < *g.progress_best - p_.h.b_d) {
    g.progress_best = m;
    g.progress_t = obs.t;
    return;
  }
  if (obs.t - g.progress_t < p_.h.stall_window) return;
  event(obs.t, StallEvent{g.id, s->id, g.phase, *g.progress_best, g.progress_t});
  renet(g, *s, obs, "stall");
}

}  // namespace stringnet
