// Swarm identification and tracking [C20 §IV-A; T23 §III-B-1].
#include "stringnet/controllers/swarm_tracking.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "stringnet/controllers/dbscan.hpp"

namespace stringnet {

Vec2 hull_centroid(const std::vector<Vec2>& pts_in) {
  const std::size_t n = pts_in.size();
  if (n == 0) return {};
  Vec2 mean;
  for (Vec2 p : pts_in) mean += p;
  mean = mean / static_cast<double>(n);
  if (n < 3) return mean;
  // Andrew's monotone chain, then the area centroid of the hull polygon (coordinates relative to
  // the mean to keep the shoelace sums well conditioned).
  std::vector<Vec2> pts;
  pts.reserve(n);
  for (Vec2 p : pts_in) pts.push_back(p - mean);
  std::sort(pts.begin(), pts.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Vec2> hull(2 * n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = n - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 1] - hull[k - 2], pts[i - 1] - hull[k - 2]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  double area2 = 0.0;
  Vec2 c;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    const double w = cross(a, b);
    area2 += w;
    c += w * (a + b);
  }
  double extent = 0.0;
  for (Vec2 p : pts) extent = std::max(extent, norm(p));
  if (hull.size() < 3 || std::abs(area2) <= 1e-12 * extent * extent) return mean;
  return mean + c / (3.0 * area2);
}

SwarmTracker::SwarmTracker(SwarmTrackingParams p) : params_(p) {}

const TrackedSwarm* SwarmTracker::find(std::optional<int> id) const {
  if (!id) return nullptr;
  for (const TrackedSwarm& s : swarms_)
    if (s.id == id) return &s;
  return nullptr;
}

std::vector<int> SwarmTracker::descendants(int id, const std::vector<int>& stop) const {
  std::vector<int> out;
  for (const TrackedSwarm& s : swarms_) {
    std::optional<int> a = s.id;  // up the line of parents: none past the initial swarm
    while (a && *a != id && std::find(stop.begin(), stop.end(), *a) == stop.end())
      a = parent_of_[static_cast<std::size_t>(*a)];
    if (a == id) out.push_back(s.id);
  }
  return out;
}

double SwarmTracker::radius_bound(int size) const {
  if (params_.num_attackers < 2 || params_.num_defenders < 3)
    return std::numeric_limits<double>::infinity();
  return swarm_radius_bound(params_.max_string_length, params_.num_defenders, size,
                            params_.num_attackers);
}

std::vector<std::optional<int>> SwarmTracker::swarm_of_attacker(int num_attackers) const {
  std::vector<std::optional<int>> out(static_cast<std::size_t>(std::max(0, num_attackers)));
  for (const TrackedSwarm& s : swarms_)
    for (int i : s.members)
      if (i < num_attackers) out[static_cast<std::size_t>(i)] = s.id;
  return out;
}

void SwarmTracker::measure(TrackedSwarm& s, const Observation& obs) const {
  std::vector<Vec2> pts;
  pts.reserve(s.members.size());
  Vec2 v;
  for (int i : s.members) {
    pts.push_back(obs.attackers[i].r);
    v += obs.attackers[i].v;
  }
  s.velocity = s.members.empty() ? Vec2{} : v / static_cast<double>(s.members.size());
  s.center = hull_centroid(pts);
  s.radius = 0.0;
  for (Vec2 p : pts) s.radius = std::max(s.radius, distance(p, s.center));
  if (!s.compact_radius || s.radius < *s.compact_radius) s.compact_radius = s.radius;
}

std::vector<std::vector<int>> SwarmTracker::cluster(const TrackedSwarm& s,
                                                    const Observation& obs) const {
  const int n = s.size();
  std::vector<ClusterPoint> pts(n);
  for (int k = 0; k < n; ++k)
    pts[k] = {obs.attackers[s.members[k]].r, obs.attackers[s.members[k]].v};
  DbscanParams dp;
  dp.min_pts = params_.min_pts;
  dp.phi = params_.phi;
  dp.eps = dbscan_eps(params_.max_string_length, params_.num_defenders, params_.num_attackers,
                      params_.min_pts);
  const ClusterResult res = dbscan(pts, dp);
  std::vector<int> label = res.label;
  // Clusters with fewer than m_pts members dissolve into noise (C20 assumes none).
  std::vector<int> count(res.num_clusters, 0);
  for (int l : label)
    if (l >= 0) ++count[l];
  for (int& l : label)
    if (l >= 0 && count[l] < params_.min_pts) l = -1;
  const bool any_cluster = std::any_of(label.begin(), label.end(), [](int l) { return l >= 0; });
  if (!any_cluster) return {s.members};  // no structure found: keep the swarm whole
  // Noise joins the cluster of its nearest clustered attacker (lowest index on ties): C20 has no
  // rule for it, and every attacker must stay in some swarm to be herded.
  std::vector<int> final_label = label;
  for (int k = 0; k < n; ++k) {
    if (label[k] >= 0) continue;
    double best = std::numeric_limits<double>::infinity();
    for (int m = 0; m < n; ++m) {
      if (label[m] < 0) continue;
      const double d = distance(pts[k].r, pts[m].r);
      if (d < best) {
        best = d;
        final_label[k] = label[m];
      }
    }
  }
  // Groups in increasing order of their smallest member (members are ascending).
  std::vector<int> remap(res.num_clusters, -1);
  std::vector<std::vector<int>> groups;
  for (int k = 0; k < n; ++k) {
    int& g = remap[final_label[k]];
    if (g < 0) {
      g = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[g].push_back(s.members[k]);
  }
  return groups;
}

bool SwarmTracker::disjoint(const std::vector<std::vector<int>>& parts,
                            const Observation& obs) const {
  std::vector<TrackedSwarm> p(parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    p[k].members = parts[k];
    measure(p[k], obs);
  }
  const double gap = dbscan_eps(params_.max_string_length, params_.num_defenders,
                                params_.num_attackers, params_.min_pts);
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = a + 1; b < p.size(); ++b)
      if (distance(p[a].center, p[b].center) <= p[a].radius + p[b].radius + gap) return false;
  return true;
}

std::vector<SwarmSplit> SwarmTracker::update(const Observation& obs,
                                             const std::vector<int>& frozen) {
  if (!initialised_) start(obs);
  drop_out_of_play(obs);
  std::vector<SwarmSplit> splits;
  std::vector<TrackedSwarm> next;
  for (TrackedSwarm& s : swarms_) {
    measure(s, obs);
    const bool is_frozen = std::find(frozen.begin(), frozen.end(), s.id) != frozen.end();
    const std::vector<std::vector<int>> parts =
        is_frozen ? std::vector<std::vector<int>>{} : split_parts(s, obs);
    if (parts.size() < 2)
      next.push_back(std::move(s));
    else
      splits.push_back(split_swarm(s, parts, obs, next));
  }
  identify_ = identify_ && swarms_.empty();
  merge(next, obs, frozen);
  std::sort(next.begin(), next.end(),
            [](const TrackedSwarm& a, const TrackedSwarm& b) { return a.id < b.id; });
  swarms_ = std::move(next);
  return splits;
}

bool SwarmTracker::in_play(const Observation& obs, int i) {
  return i < static_cast<int>(obs.attackers.size()) &&
         (obs.attacker_active.empty() || obs.attacker_active[i]);
}

void SwarmTracker::start(const Observation& obs) {
  // The attackers start as one swarm [C20 §III-1]; it is re-clustered if it is not one.
  TrackedSwarm s;
  s.id = next_id_++;
  parent_of_.emplace_back();  // none: the initial swarm
  merged_into_.emplace_back();
  for (int i = 0; i < static_cast<int>(obs.attackers.size()); ++i)
    if (in_play(obs, i)) s.members.push_back(i);
  if (!s.members.empty()) swarms_.push_back(std::move(s));
  initialised_ = true;
}

void SwarmTracker::drop_out_of_play(const Observation& obs) {
  for (TrackedSwarm& s : swarms_)
    s.members.erase(
        std::remove_if(s.members.begin(), s.members.end(), [&](int i) { return !in_play(obs, i); }),
        s.members.end());
  swarms_.erase(std::remove_if(swarms_.begin(), swarms_.end(),
                               [](const TrackedSwarm& s) { return s.members.empty(); }),
                swarms_.end());
}

std::vector<std::vector<int>> SwarmTracker::split_parts(const TrackedSwarm& s,
                                                        const Observation& obs) const {
  const bool over_bound = s.radius > radius_bound(s.size());
  const bool diverged = s.radius > params_.divergence_factor * *s.compact_radius;
  if (s.size() < 2 * params_.min_pts || (!over_bound && !diverged && !identify_)) return {};
  std::vector<std::vector<int>> parts = cluster(s, obs);
  // Below the radius bound a split must also be geometric: the parts' discs (centre, radius)
  // are more than ε_nb apart. Parts that have only begun to move apart still interleave, and
  // DBSCAN would cut them along the wrong line.
  if (parts.size() >= 2 && !over_bound && !disjoint(parts, obs)) parts.resize(1);
  return parts;
}

SwarmSplit SwarmTracker::split_swarm(const TrackedSwarm& s,
                                     const std::vector<std::vector<int>>& parts,
                                     const Observation& obs, std::vector<TrackedSwarm>& next) {
  // The child with most members keeps the id (ties: the earlier part, i.e. the one holding
  // the smaller attacker id); the others get fresh ids in part order.
  std::size_t keep = 0;
  for (std::size_t k = 1; k < parts.size(); ++k)
    if (parts[k].size() > parts[keep].size()) keep = k;
  SwarmSplit split;
  split.parent = s.id;
  split.children.push_back(s.id);
  split.sizes.push_back(static_cast<int>(parts[keep].size()));
  TrackedSwarm kept;
  kept.id = s.id;
  kept.parent = s.parent;
  kept.members = parts[keep];
  measure(kept, obs);
  next.push_back(std::move(kept));
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (k == keep) continue;
    TrackedSwarm c;
    c.id = next_id_++;
    c.parent = s.id;
    parent_of_.emplace_back(s.id);
    merged_into_.emplace_back();
    c.members = parts[k];
    measure(c, obs);
    split.children.push_back(c.id);
    split.sizes.push_back(c.size());
    next.push_back(std::move(c));
  }
  return split;
}

int SwarmTracker::merged_into(int id) const {
  while (id >= 0 && id < static_cast<int>(merged_into_.size()) &&
         merged_into_[static_cast<std::size_t>(id)])
    id = *merged_into_[static_cast<std::size_t>(id)];
  return id;
}

TrackedSwarm SwarmTracker::joined(const TrackedSwarm& kept, const TrackedSwarm& gone,
                                  const Observation& obs) const {
  TrackedSwarm m = kept;
  m.members.insert(m.members.end(), gone.members.begin(), gone.members.end());
  std::sort(m.members.begin(), m.members.end());
  m.compact_radius.reset();  // a new swarm: its compact radius starts now
  measure(m, obs);
  return m;
}

void SwarmTracker::absorb(int kept, int absorbed, const Observation& obs) {
  auto at = [&](int id) {
    return std::find_if(swarms_.begin(), swarms_.end(),
                        [&](const TrackedSwarm& s) { return s.id == id; });
  };
  const auto k = at(kept);
  const auto a = at(absorbed);
  if (kept == absorbed || k == swarms_.end() || a == swarms_.end()) return;
  *k = joined(*k, *a, obs);
  merged_into_[static_cast<std::size_t>(absorbed)] = kept;
  swarms_.erase(a);
}

void SwarmTracker::merge(std::vector<TrackedSwarm>& swarms, const Observation& obs,
                         const std::vector<int>& frozen) {
  merges_.clear();
  const double gap = dbscan_eps(params_.max_string_length, params_.num_defenders,
                                params_.num_attackers, params_.min_pts);
  auto is_frozen = [&](int id) {
    return std::find(frozen.begin(), frozen.end(), id) != frozen.end();
  };
  for (bool again = true; again;) {
    again = false;
    for (std::size_t a = 0; a < swarms.size() && !again; ++a)
      for (std::size_t b = a + 1; b < swarms.size() && !again; ++b) {
        const TrackedSwarm& x = swarms[a];
        const TrackedSwarm& y = swarms[b];
        if (is_frozen(x.id) || is_frozen(y.id) ||
            distance(x.center, y.center) >= x.radius + y.radius - gap)
          continue;
        const bool x_keeps = x.size() > y.size() || (x.size() == y.size() && x.id < y.id);
        const TrackedSwarm& gone = x_keeps ? y : x;
        TrackedSwarm m = joined(x_keeps ? x : y, gone, obs);
        if (m.radius > radius_bound(m.size())) continue;
        merges_.push_back({m.id, gone.id});
        merged_into_[gone.id] = m.id;
        const std::size_t drop = x_keeps ? b : a;
        swarms[x_keeps ? a : b] = std::move(m);
        swarms.erase(swarms.begin() + static_cast<std::ptrdiff_t>(drop));
        again = true;
      }
  }
}

}  // namespace stringnet
