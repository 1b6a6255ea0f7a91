// The closed nets of a string graph (controllers/net_geometry.hpp).
#include "stringnet/controllers/net_geometry.hpp"

#include <utility>

namespace stringnet {

std::vector<std::vector<int>> string_cycles(const std::vector<StringLink>& strings,
                                            int num_defenders) {
  const std::size_t nd = num_defenders > 0 ? static_cast<std::size_t>(num_defenders) : 0;
  auto valid = [&](const StringLink& l) {
    return l.a >= 0 && l.b >= 0 && l.a < num_defenders && l.b < num_defenders && l.a != l.b;
  };
  // Adjacency (compressed rows) in the (sorted) order of the strings, so the result is
  // deterministic: row u lists (neighbour, string index) by increasing string index.
  std::vector<int> row(nd + 1, 0);
  for (const StringLink& l : strings)
    if (valid(l)) {
      ++row[static_cast<std::size_t>(l.a) + 1];
      ++row[static_cast<std::size_t>(l.b) + 1];
    }
  for (std::size_t u = 0; u < nd; ++u) row[u + 1] += row[u];
  std::vector<std::pair<int, int>> adj(static_cast<std::size_t>(row[nd]));
  {
    std::vector<int> fill(row.begin(), row.end() - 1);
    for (std::size_t s = 0; s < strings.size(); ++s) {
      const auto [a, b] = strings[s];
      if (!valid(strings[s])) continue;
      adj[static_cast<std::size_t>(fill[a]++)] = {b, static_cast<int>(s)};
      adj[static_cast<std::size_t>(fill[b]++)] = {a, static_cast<int>(s)};
    }
  }
  // BFS spanning forest (one FIFO for all roots: every defender is queued at most once).
  std::vector<int> parent(nd, -1), depth(nd, -1), queue;
  queue.reserve(nd);
  std::vector<bool> tree_edge(strings.size(), false);
  for (int root = 0; root < num_defenders; ++root) {
    if (depth[root] >= 0 || row[root] == row[root + 1]) continue;
    depth[root] = 0;
    std::size_t head = queue.size();
    queue.push_back(root);
    while (head < queue.size()) {
      const int u = queue[head++];
      for (int e = row[u]; e < row[u + 1]; ++e) {
        const auto [w, s] = adj[static_cast<std::size_t>(e)];
        if (depth[w] >= 0) continue;
        depth[w] = depth[u] + 1;
        parent[w] = u;
        tree_edge[static_cast<std::size_t>(s)] = true;
        queue.push_back(w);
      }
    }
  }
  // Each non-tree string closes one fundamental cycle: u → … → lca → … → v, then v–u.
  std::vector<std::vector<int>> cycles;
  for (std::size_t s = 0; s < strings.size(); ++s) {
    if (tree_edge[s] || !valid(strings[s])) continue;
    const auto [a, b] = strings[s];
    std::vector<int> up_a{a}, up_b{b};
    int x = a, y = b;
    while (depth[x] > depth[y]) up_a.push_back(x = parent[x]);
    while (depth[y] > depth[x]) up_b.push_back(y = parent[y]);
    while (x != y) {
      up_a.push_back(x = parent[x]);
      up_b.push_back(y = parent[y]);
    }
    up_b.pop_back();  // the common ancestor is already the last of up_a
    up_a.insert(up_a.end(), up_b.rbegin(), up_b.rend());
    cycles.push_back(std::move(up_a));
  }
  return cycles;
}

const std::vector<std::vector<int>>& StringCycleCache::cycles(
    const std::vector<StringLink>& strings, int num_defenders) {
  if (!valid_ || num_defenders != num_defenders_ || strings != strings_) {
    cycles_ = string_cycles(strings, num_defenders);
    strings_ = strings;
    num_defenders_ = num_defenders;
    valid_ = true;
  }
  return cycles_;
}

bool inside_polygon(Vec2 p, const std::vector<Vec2>& polygon) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y))
      inside = !inside;
  }
  return inside;
}

void net_polygon(const std::vector<int>& net, const std::vector<AgentState>& defenders,
                 std::vector<Vec2>& out) {
  out.clear();
  for (int j : net) out.push_back(defenders[static_cast<std::size_t>(j)].r);
}

}  // namespace stringnet
