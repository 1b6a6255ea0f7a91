// Fading trails (trails.hpp).
#include "stringnet/render/trails.hpp"

namespace stringnet::render {

namespace {
const std::deque<Vec2> kEmpty;
}

Trails::Trails(int length, double min_interval_s)
    : length_(length), min_interval_s_(min_interval_s) {}

void Trails::clear() {
  attackers_.clear();
  defenders_.clear();
  has_sample_ = false;
}

void Trails::push(const Snapshot& snapshot) {
  if (has_sample_ && snapshot.t < last_t_) clear();
  if (has_sample_ && snapshot.t - last_t_ < min_interval_s_ - 1e-9) return;
  for (const AgentSnapshot& a : snapshot.agents) {
    if (a.id < 0) continue;
    auto& team = a.team == Team::attacker ? attackers_ : defenders_;
    const auto idx = static_cast<std::size_t>(a.id);
    if (team.size() <= idx) team.resize(idx + 1);
    std::deque<Vec2>& d = team[idx];
    d.push_back(a.r);
    while (static_cast<int>(d.size()) > length_) d.pop_front();
  }
  has_sample_ = true;
  last_t_ = snapshot.t;
}

const std::deque<Vec2>& Trails::trail(Team team, int id) const {
  const auto& t = team == Team::attacker ? attackers_ : defenders_;
  if (id < 0 || static_cast<std::size_t>(id) >= t.size()) return kEmpty;
  return t[static_cast<std::size_t>(id)];
}

}  // namespace stringnet::render
