// DBSCAN [C20 §IV-A] against a brute-force O(n²) DBSCAN written here, and the C20 radius bounds.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "stringnet/controllers/dbscan.hpp"
#include "stringnet/model/random.hpp"

using namespace stringnet;

namespace {

/// q ∈ N(p) by the definition: d² = Δr·Δr + φ Δv·Δv ≤ ε².
bool neighbours(const ClusterPoint& p, const ClusterPoint& q, const DbscanParams& prm) {
  const double dx = p.r.x - q.r.x, dy = p.r.y - q.r.y;
  double d2 = dx * dx + dy * dy;
  if (prm.phi > 0.0) {
    const double dvx = p.v.x - q.v.x, dvy = p.v.y - q.v.y;
    d2 += prm.phi * (dvx * dvx + dvy * dvy);
  }
  return d2 <= prm.eps * prm.eps;
}

struct BruteForce {
  std::vector<bool> core;
  std::vector<int> component;  // per core point, its connected component; -1 otherwise
  std::vector<std::vector<int>> core_neighbours;
};

/// Brute-force DBSCAN: all n² distances, components of the core graph by depth-first search.
BruteForce brute_force(const std::vector<ClusterPoint>& pts, const DbscanParams& prm) {
  const std::size_t n = pts.size();
  BruteForce b;
  b.core.assign(n, false);
  b.component.assign(n, -1);
  b.core_neighbours.resize(n);
  std::vector<std::vector<int>> nb(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (neighbours(pts[i], pts[j], prm)) nb[i].push_back(static_cast<int>(j));
  for (std::size_t i = 0; i < n; ++i) b.core[i] = static_cast<int>(nb[i].size()) >= prm.min_pts;
  for (std::size_t i = 0; i < n; ++i)
    for (int j : nb[i])
      if (b.core[static_cast<std::size_t>(j)]) b.core_neighbours[i].push_back(j);
  int next = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (!b.core[s] || b.component[s] >= 0) continue;
    std::vector<int> stack{static_cast<int>(s)};
    b.component[s] = next;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      for (int j : b.core_neighbours[static_cast<std::size_t>(i)])
        if (b.component[static_cast<std::size_t>(j)] < 0) {
          b.component[static_cast<std::size_t>(j)] = next;
          stack.push_back(j);
        }
    }
    ++next;
  }
  return b;
}

/// Checks a DBSCAN result against the brute force: same core points, same partition of the core
/// points, same noise, borders in a cluster of one of their core neighbours (here: of the lowest
/// index, the documented rule), clusters numbered by smallest member index.
void check_against_brute_force(const std::vector<ClusterPoint>& pts, const DbscanParams& prm) {
  const ClusterResult r = dbscan(pts, prm);
  const BruteForce b = brute_force(pts, prm);
  const std::size_t n = pts.size();
  REQUIRE(r.label.size() == n);
  REQUIRE(r.core.size() == n);
  std::map<int, int> label_of_component, component_of_label;
  for (std::size_t i = 0; i < n; ++i) {
    INFO("point " << i);
    REQUIRE(r.core[i] == b.core[i]);
    if (b.core[i]) {
      REQUIRE(r.label[i] >= 0);
      auto [it1, new1] = label_of_component.emplace(b.component[i], r.label[i]);
      auto [it2, new2] = component_of_label.emplace(r.label[i], b.component[i]);
      REQUIRE(it1->second == r.label[i]);      // one label per component
      REQUIRE(it2->second == b.component[i]);  // one component per label
    } else if (b.core_neighbours[i].empty()) {
      REQUIRE(r.label[i] == -1);  // noise
    } else {
      bool in_neighbour_cluster = false;
      for (int j : b.core_neighbours[i])
        in_neighbour_cluster |= r.label[static_cast<std::size_t>(j)] == r.label[i];
      REQUIRE(in_neighbour_cluster);
      const int lowest =
          *std::min_element(b.core_neighbours[i].begin(), b.core_neighbours[i].end());
      REQUIRE(r.label[i] == r.label[static_cast<std::size_t>(lowest)]);
    }
  }
  REQUIRE(r.num_clusters == static_cast<int>(label_of_component.size()));
  int next = 0;  // first appearance of labels in index order: 0, 1, 2, ...
  for (int l : r.label)
    if (l >= next) {
      REQUIRE(l == next);
      ++next;
    }
}

/// Gaussian blobs (with a shared velocity per blob) plus uniform noise in a box of side `side`.
std::vector<ClusterPoint> blobs(std::size_t n, int num_blobs, double sigma, double side,
                                double velocity_spread, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<ClusterPoint> centers(static_cast<std::size_t>(num_blobs));
  for (auto& c : centers) {
    c.r = {side * uniform01(rng), side * uniform01(rng)};
    c.v = {velocity_spread * normal01(rng), velocity_spread * normal01(rng)};
  }
  std::vector<ClusterPoint> pts(n);
  for (auto& p : pts) {
    if (uniform01(rng) < 0.15) {
      p.r = {side * uniform01(rng), side * uniform01(rng)};
      p.v = {velocity_spread * normal01(rng), velocity_spread * normal01(rng)};
    } else {
      const auto& c = centers[static_cast<std::size_t>(rng() % centers.size())];
      p.r = {c.r.x + sigma * normal01(rng), c.r.y + sigma * normal01(rng)};
      p.v = {c.v.x + 0.1 * velocity_spread * normal01(rng),
             c.v.y + 0.1 * velocity_spread * normal01(rng)};
    }
  }
  return pts;
}

}  // namespace

TEST_CASE("DBSCAN equals brute force on random 2-D sets", "[controllers][dbscan]") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto pts = blobs(700, 8, 0.6, 20.0, 0.0, seed);
    for (double eps : {0.15, 0.4, 0.9, 2.5}) {
      for (int min_pts : {1, 2, 3, 5, 12}) {
        INFO("seed " << seed << " eps " << eps << " min_pts " << min_pts);
        check_against_brute_force(pts, {eps, min_pts, 0.0});
      }
    }
  }
}

TEST_CASE("DBSCAN equals brute force with the 4-D metric diag(1,1,phi,phi)",
          "[controllers][dbscan]") {
  for (std::uint64_t seed = 11; seed <= 15; ++seed) {
    const auto pts = blobs(600, 6, 0.8, 15.0, 2.0, seed);
    for (double phi : {0.01, 0.1, 0.5, 1.0}) {
      for (double eps : {0.5, 1.2}) {
        for (int min_pts : {3, 6}) {
          INFO("seed " << seed << " phi " << phi << " eps " << eps << " min_pts " << min_pts);
          check_against_brute_force(pts, {eps, min_pts, phi});
        }
      }
    }
  }
}

TEST_CASE("DBSCAN on lattices: the neighbourhood is closed (d <= eps)", "[controllers][dbscan]") {
  // Unit lattice with ε = 1: each point has its four axis neighbours at distance exactly 1, which
  // lie on cell boundaries; with m_pts = 5 every interior point is core.
  std::vector<ClusterPoint> pts;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 12; ++x) pts.push_back({{double(x), double(y)}, {}});
  check_against_brute_force(pts, {1.0, 5, 0.0});
  const ClusterResult r = dbscan(pts, {1.0, 5, 0.0});
  CHECK(r.num_clusters == 1);
  CHECK(r.core[13]);        // (1,1): itself + 4 at distance exactly 1
  CHECK_FALSE(r.core[0]);   // a lattice corner: 3 neighbours
  CHECK(r.label[0] == -1);  // the corner's neighbours (0,1), (1,0) are edge points, not core
  CHECK(r.label[1] == 0);   // (1,0) is a border point of the cluster
  // Duplicated points are neighbours of each other.
  std::vector<ClusterPoint> dup(4, ClusterPoint{{3.0, -2.0}, {}});
  const ClusterResult d = dbscan(dup, {1e-9, 4, 0.0});
  CHECK(d.num_clusters == 1);
  CHECK(std::all_of(d.core.begin(), d.core.end(), [](bool c) { return c; }));
}

TEST_CASE("DBSCAN with huge and widely spread coordinates", "[controllers][dbscan]") {
  std::mt19937_64 rng(7);
  // Far from the origin: cell indices beyond 32 bits.
  std::vector<ClusterPoint> far;
  far.reserve(300);
  for (int i = 0; i < 300; ++i)
    far.push_back({{1e13 + 40.0 * uniform01(rng), -3e12 + 40.0 * uniform01(rng)}, {}});
  check_against_brute_force(far, {1.5, 3, 0.0});
  // Sparse over a huge range (the comparison-sort path, and cells wider than ε).
  std::vector<ClusterPoint> spread;
  for (int i = 0; i < 200; ++i) {
    const double scale = std::pow(10.0, 300.0 * uniform01(rng));
    spread.push_back({{scale * (uniform01(rng) - 0.5), scale * (uniform01(rng) - 0.5)}, {}});
  }
  for (int i = 0; i < 100; ++i) spread.push_back({{uniform01(rng), uniform01(rng)}, {}});
  spread.push_back({{1.7e308, -1.7e308}, {}});
  spread.push_back({{-1.7e308, 1.7e308}, {}});
  check_against_brute_force(spread, {0.2, 3, 0.0});
  // Sparse points over a wide box (more cells than points).
  std::vector<ClusterPoint> sparse;
  sparse.reserve(450);
  for (int i = 0; i < 400; ++i)
    sparse.push_back({{1e6 * uniform01(rng), 1e3 * uniform01(rng)}, {}});
  for (int i = 0; i < 50; ++i) sparse.push_back({{5e5 + uniform01(rng), 5e2 + uniform01(rng)}, {}});
  check_against_brute_force(sparse, {0.3, 2, 0.0});
}

TEST_CASE("DBSCAN edge cases", "[controllers][dbscan]") {
  const ClusterResult empty = dbscan({}, {1.0, 3, 0.0});
  CHECK(empty.label.empty());
  CHECK(empty.num_clusters == 0);
  const auto pts = blobs(100, 3, 0.5, 10.0, 0.0, 3);
  for (double eps : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), 1e200}) {
    const ClusterResult r = dbscan(pts, {eps, 3, 0.0});
    CHECK(r.num_clusters == 0);
    CHECK(std::all_of(r.label.begin(), r.label.end(), [](int l) { return l == -1; }));
  }
  const ClusterResult all_core = dbscan(pts, {0.01, 1, 0.0});
  CHECK(std::all_of(all_core.core.begin(), all_core.core.end(), [](bool c) { return c; }));
  const ClusterResult single = dbscan({ClusterPoint{{1, 2}, {3, 4}}}, {1.0, 2, 0.5});
  CHECK(single.label == std::vector<int>{-1});
}

TEST_CASE("DbscanClusterer reports optimal, or error on bad input", "[controllers][dbscan]") {
  const auto pts = blobs(300, 4, 0.5, 10.0, 1.0, 5);
  DbscanClusterer c({0.7, 3, 0.1});
  const auto out = c.solve(pts, Budget{1.0});
  CHECK(out.status == SolveStatus::optimal);
  CHECK(out.result.label == dbscan(pts, {0.7, 3, 0.1}).label);
  auto bad = pts;
  bad[10].v.y = std::numeric_limits<double>::infinity();
  CHECK(c.solve(bad, Budget{1.0}).status == SolveStatus::error);
  CHECK(DbscanClusterer({-1.0, 3, 0.0}).solve(pts, Budget{1.0}).status == SolveStatus::error);
  CHECK(DbscanClusterer({1.0, 3, -0.5}).solve(pts, Budget{1.0}).status == SolveStatus::error);
}

TEST_CASE("C20 radius bounds", "[controllers][dbscan]") {
  // ρ̄_ac = (R̄_s/2)·cot(π/N_d): R̄_s = 10, N_d = 18 → 5·cot(10°) = 28.356409098088548.
  CHECK(max_enclosable_radius(10.0, 18) == Approx(28.356409098088548).epsilon(1e-14));
  CHECK(max_enclosable_radius(2.0, 4) == Approx(1.0).epsilon(1e-14));  // cot 45° = 1
  CHECK(max_enclosable_radius(10.0, 6) ==
        Approx(5.0 * std::sqrt(3.0)).epsilon(1e-14));  // cot 30° = √3
  // ε_nb = ρ̄_ac (m_pts − 1)/(N_a − 1): 28.356409098088548 · 2/17.
  CHECK(dbscan_eps(10.0, 18, 18, 3) == Approx(3.336048129186888).epsilon(1e-14));
  // ρ̄_ac,k = ρ̄_ac (|A_k| − 1)/(N_a − 1): |A_k| = 5 → ·4/17; |A_k| = 13 → ·12/17.
  CHECK(swarm_radius_bound(10.0, 18, 5, 18) == Approx(6.672096258373776).epsilon(1e-14));
  CHECK(swarm_radius_bound(10.0, 18, 13, 18) == Approx(20.01628877512133).epsilon(1e-14));
  // A whole swarm (|A_k| = N_a) may spread to ρ̄_ac.
  CHECK(swarm_radius_bound(10.0, 18, 18, 18) ==
        Approx(max_enclosable_radius(10.0, 18)).epsilon(1e-14));
}
