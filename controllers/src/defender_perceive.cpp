// Perceive: the defenders' swarm tracking [C20 §IV-A], within the sensing zone [T21 Assumption 1].
#include <vector>
#include "defender_common.hpp"

namespace stringnet {

void DefenderTeam::perceive(const Observation& obs) {
  // Swarms held in a closed net are not re-clustered: the net contains them, whatever their
  // spread inside it. The single-swarm baseline [T21] never re-clusters: one net for all.
  const bool single = p_.h.method == HerdingMethod::single;
  std::vector<int> frozen;
  for (const DefenderGroup& g : groups_)
    if ((single || net_closed(g)) && g.swarm) frozen.push_back(*g.swarm);
  std::vector<SwarmSplit> splits;
  if (p_.h.sensing_radius || !interceptors_.empty()) {
    Observation sensed = obs;
    sensed.attacker_active.resize(obs.attackers.size(), true);
    // Only attackers inside the central sensing zone Z_d are seen [T21 Assumption 1].
    if (p_.h.sensing_radius)
      for (std::size_t i = 0; i < obs.attackers.size(); ++i)
        if (distance(obs.attackers[i].r, p_.protected_area.center) > *p_.h.sensing_radius)
          sensed.attacker_active[i] = false;
    // A stray with an interceptor leaves its swarm for good (interception.cpp).
    for (const Interceptor& c : interceptors_) sensed.attacker_active[c.attacker] = false;
    splits = tracker_.update(sensed, frozen);
  } else {
    splits = tracker_.update(obs, frozen);
  }
  for (const SwarmMerge& m : tracker_.merges()) event(obs.t, SwarmMergeEvent{m.kept, m.absorbed});
  for (const SwarmSplit& s : splits) {
    SwarmSplitEvent e{s.parent, {}};
    for (std::size_t k = 0; k < s.children.size(); ++k)
      e.children.push_back({s.children[k], s.sizes[k]});
    event(obs.t, std::move(e));
  }
}

}  // namespace stringnet
