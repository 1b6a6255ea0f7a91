// The closed nets of a string graph (controllers/net_geometry.hpp).
#include <queue>
#include <utility>

#include "stringnet/controllers/net_geometry.hpp"

namespace stringnet {

std::vector<std::vector<int>> string_cycles(const std::vector<StringLink>& strings,
                                            int num_defenders) {
  // Adjacency in the (sorted) order of the strings, so the result is deterministic.
  std::vector<std::vector<std::pair<int, int>>> adj(static_cast<std::size_t>(num_defenders));
  for (std::size_t s = 0; s < strings.size(); ++s) {
    const auto [a, b] = strings[s];
    if (a < 0 || b < 0 || a >= num_defenders || b >= num_defenders || a == b) continue;
    adj[a].push_back({b, static_cast<int>(s)});
    adj[b].push_back({a, static_cast<int>(s)});
  }
  // BFS spanning forest.
  std::vector<int> parent(adj.size(), -1), depth(adj.size(), -1);
  std::vector<bool> tree_edge(strings.size(), false);
  for (int root = 0; root < num_defenders; ++root) {
    if (depth[root] >= 0 || adj[root].empty()) continue;
    depth[root] = 0;
    std::queue<int> q;
    q.push(root);
    while (!q.empty()) {
      const int u = q.front();
      q.pop();
      for (const auto& [w, s] : adj[u]) {
        if (depth[w] >= 0) continue;
        depth[w] = depth[u] + 1;
        parent[w] = u;
        tree_edge[s] = true;
        q.push(w);
      }
    }
  }
  // Each non-tree string closes one fundamental cycle: u → … → lca → … → v, then v–u.
  std::vector<std::vector<int>> cycles;
  for (std::size_t s = 0; s < strings.size(); ++s) {
    const auto [a, b] = strings[s];
    if (tree_edge[s] || a < 0 || b < 0 || a >= num_defenders || b >= num_defenders || a == b)
      continue;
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

}  // namespace stringnet
