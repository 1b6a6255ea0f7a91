// Overlapping nets (ours): two enclosing groups whose formation circles overlap cannot both
// reach their slots, so the two swarms become one and the two groups one group that encloses
// the union from where its defenders are. docs/method.md "Overlapping nets" gives the case that
// needs it and the measured effect.
#include <cstddef>
#include <optional>

#include "defender_common.hpp"

namespace stringnet {

namespace {

/// The formation circles of two enclosing groups overlap: their swarms' centres are closer than
/// the sum of the net radii ρ_sn (a net reaches its slots only on its own circle [C20 §III-3], and
/// two circles that intersect put slots of each net inside the other).
bool circles_overlap(const DefenderGroup& g, const TrackedSwarm& a, const DefenderGroup& h,
                     const TrackedSwarm& b) {
  return distance(a.center, b.center) < g.rho_sn + h.rho_sn;
}

}  // namespace

void DefenderTeam::join_overlapping_nets(const Observation& obs) {
  for (bool again = true; again;) {
    again = false;
    for (std::size_t gi = 0; gi < groups_.size() && !again; ++gi)
      for (std::size_t hi = gi + 1; hi < groups_.size() && !again; ++hi) {
        DefenderGroup& g = groups_[gi];
        DefenderGroup& h = groups_[hi];
        if (g.phase != Phase::enclosing || h.phase != Phase::enclosing) continue;
        const TrackedSwarm* a = tracker_.find(g.swarm);
        const TrackedSwarm* b = tracker_.find(h.swarm);
        if (!a || !b || a->id == b->id || !circles_overlap(g, *a, h, *b)) continue;
        // The union must fit one net of both groups' defenders (the disc that covers both
        // swarms' discs bounds its radius) and stay one swarm (its radius bound, or the tracker
        // splits it again at once).
        const double union_radius = 0.5 * (distance(a->center, b->center) + a->radius + b->radius);
        const int n = static_cast<int>(g.members.size() + h.members.size());
        if (union_radius > tracker_.radius_bound(a->size() + b->size())) continue;
        if (n < 3 || needed_net_radius(union_radius) > max_net_radius(n)) continue;
        // The larger group keeps its id (ties: the smaller id), as the merge rule does; so does
        // its swarm.
        const bool g_keeps = g.members.size() > h.members.size() ||
                             (g.members.size() == h.members.size() && g.id < h.id);
        DefenderGroup& keep = g_keeps ? g : h;
        const DefenderGroup& gone = g_keeps ? h : g;
        const int kept_swarm = *keep.swarm, absorbed_swarm = *gone.swarm;
        const int keep_id = keep.id, gone_id = gone.id;
        keep.members.insert(keep.members.end(), gone.members.begin(), gone.members.end());
        tracker_.absorb(kept_swarm, absorbed_swarm, obs);
        event(obs.t, SwarmMergeEvent{kept_swarm, absorbed_swarm});
        event(obs.t, GroupMergeEvent{keep_id, gone_id, kept_swarm});
        groups_.erase(groups_.begin() + static_cast<std::ptrdiff_t>(g_keeps ? hi : gi));
        for (DefenderGroup& k : groups_)
          if (k.id == keep_id)
            enclose_in_place(k, *tracker_.find(kept_swarm), obs, "nets_overlap", std::nullopt);
        again = true;
      }
  }
}

}  // namespace stringnet
