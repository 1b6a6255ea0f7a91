// Exact DBSCAN (Ester et al., KDD 1996) on x = [r; v] with d² = Δxᵀ diag(1, 1, φ, φ) Δx
// [C20 §IV-A], accelerated by a 2-D grid over positions.
//
// Definitions (the ones the tests' brute force checks):
//   N(p) = { q : d(p, q) ≤ ε }, evaluated as d² ≤ ε² (p ∈ N(p));  p is core when |N(p)| ≥ m_pts;
//   clusters = connected components of the core points under "q ∈ N(p)";
//   a non-core point with a core neighbour is a border point of the cluster of its lowest-index
//   core neighbour; every other point is noise.
// The neighbourhood is closed (d ≤ ε), as in Ester et al. and scikit-learn, so results match
// scikit-learn's DBSCAN; C20 writes d < ε, which differs only for pairs at exactly distance ε.
//
// Why the grid is exact: d² ≥ Δx² + Δy², so a neighbour q of p has |Δx| ≤ ε and |Δy| ≤ ε. With
// cells of side h ≥ ε(1 + 2⁻¹⁰) and cell coordinates ⌊x/h⌋ computed on |x/h| < 2⁴⁰ (where the
// rounding error of x/h is below 2⁻¹³), the cell coordinates of p and q differ by at most one in
// each axis even after rounding, so q lies in the 3×3 block of cells around p's cell.
// Memory is O(n): the points are sorted by cell (a counting sort when the occupied bounding box
// has O(n) cells, a comparison sort otherwise), and no neighbour list is ever stored:
//   1. core pass: count neighbours per point, stopping at m_pts (dense points stop early);
//   2. union-find over core–core neighbour pairs: first within each cell (stopping once the
//      cell's core points are one set), then between neighbouring cells, each unordered pair of
//      cells once; two cells that are each one set need a single neighbour pair (or none, when
//      they already share a root), so dense regions cost O(1) per pair of cells;
//   3. border pass: each non-core point scans its 3×3 block for its lowest-index core neighbour;
//   4. labels: clusters numbered in order of their smallest member index.
#include "stringnet/controllers/dbscan.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>

namespace stringnet {
namespace {

/// A point as the metric sees it: position only (φ = 0) or position and velocity.
struct State2 {
  double x, y;
};
struct State4 {
  double x, y, vx, vy;
};

/// q ∈ N(p): d² = Δr·Δr (+ φ Δv·Δv) ≤ ε².
inline bool is_neighbour(const State2& p, const State2& q, double eps2, double) {
  const double dx = p.x - q.x;
  const double dy = p.y - q.y;
  return dx * dx + dy * dy <= eps2;
}
inline bool is_neighbour(const State4& p, const State4& q, double eps2, double phi) {
  const double dx = p.x - q.x;
  const double dy = p.y - q.y;
  const double dvx = p.vx - q.vx;
  const double dvy = p.vy - q.vy;
  return dx * dx + dy * dy + phi * (dvx * dvx + dvy * dvy) <= eps2;
}
inline void load(State2& s, const ClusterPoint& p) { s = {p.r.x, p.r.y}; }
inline void load(State4& s, const ClusterPoint& p) { s = {p.r.x, p.r.y, p.v.x, p.v.y}; }

/// Points of a block of cells: a contiguous range of the cell-sorted arrays.
struct Range {
  std::uint32_t begin = 0, end = 0;
};

/// One occupied grid cell: its points, and for the rows cy−1, cy, cy+1 the points of the cells
/// cx−1..cx+1 of that row (contiguous because the points are sorted by (cy, cx)).
struct Cell {
  Range own;
  Range row[3];
};

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// Union-find over the cell-sorted indices; a root is the smallest index of its set.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
  }
  std::uint32_t find(std::uint32_t a) {
    while (parent_[a] != a) {  // path halving
      parent_[a] = parent_[parent_[a]];
      a = parent_[a];
    }
    return a;
  }
  /// Joins two different roots; returns the new root.
  std::uint32_t unite_roots(std::uint32_t ra, std::uint32_t rb) {
    if (rb < ra) std::swap(ra, rb);
    parent_[rb] = ra;
    return ra;
  }

 private:
  std::vector<std::uint32_t> parent_;
};

/// The cell index of the grid: points sorted by cell (cy, cx), the occupied cells in that order.
struct CellIndex {
  std::vector<std::uint32_t> orig;     // original index of each sorted point
  std::vector<std::uint32_t> cell_of;  // cell of each sorted point
  std::vector<Cell> cells;             // occupied cells, in (cy, cx) order
};

/// The grid: the cell index and the points' states, cell-sorted.
template <class State>
struct Grid : CellIndex {
  std::vector<State> x;
};

/// Each point's cell (cx, cy) and the cells' bounding box.
struct CellCoordinates {
  std::vector<std::int64_t> cx, cy;
  std::int64_t cx_min = std::numeric_limits<std::int64_t>::max(), cy_min = cx_min;
  std::int64_t cx_max = std::numeric_limits<std::int64_t>::min(), cy_max = cx_max;
};

CellCoordinates cell_coordinates(const std::vector<ClusterPoint>& points, double eps) {
  const std::size_t n = points.size();
  double max_abs = 0.0;
  for (const auto& p : points) max_abs = std::max({max_abs, std::abs(p.r.x), std::abs(p.r.y)});
  // Cell side h: ε(1 + 2⁻¹⁰) (the margin absorbs the rounding of x/h), enlarged for huge
  // coordinates so that |x/h| < 2⁴⁰ (exact candidates still; only more of them per cell).
  const double h = std::max(eps * (1.0 + 0x1p-10), max_abs * 0x1p-40);
  CellCoordinates c;
  c.cx.resize(n);
  c.cy.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    c.cx[i] = static_cast<std::int64_t>(std::floor(points[i].r.x / h));
    c.cy[i] = static_cast<std::int64_t>(std::floor(points[i].r.y / h));
    c.cx_min = std::min(c.cx_min, c.cx[i]);
    c.cx_max = std::max(c.cx_max, c.cx[i]);
    c.cy_min = std::min(c.cy_min, c.cy[i]);
    c.cy_max = std::max(c.cy_max, c.cy[i]);
  }
  return c;
}

/// Dense bounding box (w × rows cells): counting sort by cell id (cy − cy_min)·W + (cx − cx_min),
/// stable, and the row ranges read off the cell offsets (cells of one row are consecutive ids).
void index_dense(CellIndex& g, CellCoordinates c, std::size_t w, std::size_t rows) {
  const std::size_t n = c.cx.size();
  std::vector<std::uint32_t> id(n);
  std::vector<std::uint32_t> start(w * rows + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    id[i] = static_cast<std::uint32_t>(static_cast<std::size_t>(c.cy[i] - c.cy_min) * w +
                                       static_cast<std::size_t>(c.cx[i] - c.cx_min));
    ++start[id[i] + 1];
  }
  c = {};  // the coordinates are no longer needed
  for (std::size_t k = 0; k < w * rows; ++k) start[k + 1] += start[k];
  {
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) g.orig[next[id[i]]++] = static_cast<std::uint32_t>(i);
  }
  for (std::size_t y = 0; y < rows; ++y) {
    for (std::size_t x = 0; x < w; ++x) {
      const std::size_t k = y * w + x;
      if (start[k] == start[k + 1]) continue;
      Cell cell;
      cell.own = {start[k], start[k + 1]};
      const std::size_t x0 = x > 0 ? x - 1 : 0, x1 = std::min(x + 1, w - 1);
      for (int dy = -1; dy <= 1; ++dy) {
        if ((dy < 0 && y == 0) || (dy > 0 && y + 1 == rows)) continue;  // empty range
        const std::size_t row = static_cast<std::size_t>(static_cast<std::int64_t>(y) + dy) * w;
        cell.row[dy + 1] = {start[row + x0], start[row + x1 + 1]};
      }
      for (std::uint32_t p = cell.own.begin; p < cell.own.end; ++p)
        g.cell_of[p] = static_cast<std::uint32_t>(g.cells.size());
      g.cells.push_back(cell);
    }
  }
}

/// Sparse: comparison sort by (cy, cx, index), then the row ranges by one monotone pointer per dy
/// (the keys (cy + dy, cx − 1) are non-decreasing in (cy, cx) order).
void index_sparse(CellIndex& g, const CellCoordinates& c) {
  const std::size_t n = c.cx.size();
  const std::vector<std::int64_t>& cx = c.cx;
  const std::vector<std::int64_t>& cy = c.cy;
  std::iota(g.orig.begin(), g.orig.end(), std::uint32_t{0});
  std::sort(g.orig.begin(), g.orig.end(), [&](std::uint32_t a, std::uint32_t b) {
    if (cy[a] != cy[b]) return cy[a] < cy[b];
    if (cx[a] != cx[b]) return cx[a] < cx[b];
    return a < b;
  });
  std::vector<std::int64_t> ccx, ccy;  // cell coordinates of the occupied cells
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = g.orig[k];
    if (k == 0 || cx[i] != ccx.back() || cy[i] != ccy.back()) {
      Cell cell;
      cell.own.begin = static_cast<std::uint32_t>(k);
      g.cells.push_back(cell);
      ccx.push_back(cx[i]);
      ccy.push_back(cy[i]);
    }
    g.cells.back().own.end = static_cast<std::uint32_t>(k + 1);
    g.cell_of[k] = static_cast<std::uint32_t>(g.cells.size() - 1);
  }
  const std::size_t m = g.cells.size();
  auto less = [&](std::size_t k, std::int64_t y, std::int64_t x) {
    return ccy[k] < y || (ccy[k] == y && ccx[k] < x);
  };
  for (int dy = -1; dy <= 1; ++dy) {
    std::size_t p = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const std::int64_t y = ccy[k] + dy;
      while (p < m && less(p, y, ccx[k] - 1)) ++p;
      std::size_t q = p;
      while (q < m && less(q, y, ccx[k] + 2)) ++q;
      Range& r = g.cells[k].row[dy + 1];
      r.begin = p < m ? g.cells[p].own.begin : static_cast<std::uint32_t>(n);
      r.end = q > p ? g.cells[q - 1].own.end : r.begin;
    }
  }
}

template <class State>
Grid<State> build_grid(const std::vector<ClusterPoint>& points, double eps) {
  const std::size_t n = points.size();
  Grid<State> g;
  if (n == 0) return g;  // no cells (and no bounding box to measure)
  CellCoordinates c = cell_coordinates(points, eps);
  g.orig.resize(n);
  g.x.resize(n);
  g.cell_of.resize(n);
  const double width = static_cast<double>(c.cx_max - c.cx_min) + 1.0;
  const double height = static_cast<double>(c.cy_max - c.cy_min) + 1.0;
  if (width * height <= 4.0 * static_cast<double>(n) + 1024.0)
    index_dense(g, std::move(c), static_cast<std::size_t>(width), static_cast<std::size_t>(height));
  else
    index_sparse(g, c);
  for (std::size_t k = 0; k < n; ++k) load(g.x[k], points[g.orig[k]]);
  return g;
}

/// 1. Core pass: |N(p)| ≥ m_pts, own cell first (most likely neighbours), early exit.
template <class State>
std::vector<std::uint8_t> core_points(const Grid<State>& g, const DbscanParams& params) {
  const double eps2 = params.eps * params.eps;
  const auto& x = g.x;
  std::vector<std::uint8_t> core(x.size(), 0);
  for (const Cell& c : g.cells) {
    const Range ranges[5] = {
        c.own, {c.row[1].begin, c.own.begin}, {c.own.end, c.row[1].end}, c.row[0], c.row[2]};
    for (std::uint32_t i = c.own.begin; i < c.own.end; ++i) {
      int count = 0;
      for (const Range& r : ranges)
        for (std::uint32_t j = r.begin; j < r.end && count < params.min_pts; ++j)
          count += is_neighbour(x[i], x[j], eps2, params.phi) ? 1 : 0;
      core[i] = count >= params.min_pts ? 1 : 0;
    }
  }
  return core;
}

/// 2. Union-find over core–core neighbour pairs: the clusters' core sets.
template <class State>
DisjointSets join_cores(const Grid<State>& g, const std::vector<std::uint8_t>& core,
                        const DbscanParams& params) {
  const double eps2 = params.eps * params.eps;
  const double phi = params.phi;
  const auto& x = g.x;
  const std::size_t num_cells = g.cells.size();
  // 2a. Within each cell, stopping once the cell's core points form one set.
  DisjointSets sets(x.size());
  std::vector<std::uint32_t> rep(num_cells, kNone);  // a core point of the cell
  std::vector<std::uint8_t> uniform(num_cells, 0);   // the cell's core points are one set
  for (std::size_t ci = 0; ci < num_cells; ++ci) {
    const Range own = g.cells[ci].own;
    std::uint32_t components = 0;
    for (std::uint32_t i = own.begin; i < own.end; ++i) {
      if (!core[i]) continue;
      if (rep[ci] == kNone) rep[ci] = i;
      ++components;
    }
    for (std::uint32_t i = own.begin; i < own.end && components > 1; ++i) {
      if (!core[i]) continue;
      std::uint32_t ri = sets.find(i);
      for (std::uint32_t j = i + 1; j < own.end && components > 1; ++j) {
        if (!core[j]) continue;
        const std::uint32_t rj = sets.find(j);
        if (rj != ri && is_neighbour(x[i], x[j], eps2, phi)) {
          ri = sets.unite_roots(ri, rj);
          --components;
        }
      }
    }
    uniform[ci] = components <= 1 ? 1 : 0;
  }
  // 2b. Between neighbouring cells, each unordered pair once: a cell with its right neighbour
  // and with the cells of the row above. Two uniform cells need one neighbour pair at most.
  auto join_cells = [&](std::size_t a, std::size_t b) {
    const Range ra = g.cells[a].own, rb = g.cells[b].own;
    if (uniform[a] && uniform[b]) {
      const std::uint32_t root_a = sets.find(rep[a]), root_b = sets.find(rep[b]);
      if (root_a == root_b) return;
      for (std::uint32_t i = ra.begin; i < ra.end; ++i) {
        if (!core[i]) continue;
        for (std::uint32_t j = rb.begin; j < rb.end; ++j)
          if (core[j] && is_neighbour(x[i], x[j], eps2, phi)) {
            sets.unite_roots(root_a, root_b);
            return;
          }
      }
      return;
    }
    for (std::uint32_t i = ra.begin; i < ra.end; ++i) {
      if (!core[i]) continue;
      std::uint32_t ri = sets.find(i);
      for (std::uint32_t j = rb.begin; j < rb.end; ++j) {
        if (!core[j]) continue;
        const std::uint32_t rj = sets.find(j);
        if (rj != ri && is_neighbour(x[i], x[j], eps2, phi)) ri = sets.unite_roots(ri, rj);
      }
    }
  };
  for (std::size_t ci = 0; ci < num_cells; ++ci) {
    if (rep[ci] == kNone) continue;
    const Cell& c = g.cells[ci];
    if (c.own.end < c.row[1].end) {  // the right neighbour (cx + 1, cy)
      const std::size_t right = g.cell_of[c.own.end];
      if (rep[right] != kNone) join_cells(ci, right);
    }
    for (std::uint32_t k = c.row[2].begin; k < c.row[2].end;) {  // the row above
      const std::size_t above = g.cell_of[k];
      if (rep[above] != kNone) join_cells(ci, above);
      k = g.cells[above].own.end;
    }
  }
  return sets;
}

/// 3. Border pass: the core point whose cluster each point joins (itself for a core point; for a
/// border point its lowest-index core neighbour; kNone for noise).
template <class State>
std::vector<std::uint32_t> anchors(const Grid<State>& g, const std::vector<std::uint8_t>& core,
                                   const DbscanParams& params) {
  const double eps2 = params.eps * params.eps;
  const auto& x = g.x;
  std::vector<std::uint32_t> anchor(x.size(), kNone);
  for (const Cell& c : g.cells) {
    for (std::uint32_t i = c.own.begin; i < c.own.end; ++i) {
      if (core[i]) {
        anchor[i] = i;
        continue;
      }
      std::uint32_t best_orig = kNone;
      for (const Range& r : c.row)
        for (std::uint32_t j = r.begin; j < r.end; ++j)
          if (core[j] && g.orig[j] < best_orig && is_neighbour(x[i], x[j], eps2, params.phi)) {
            best_orig = g.orig[j];
            anchor[i] = j;
          }
    }
  }
  return anchor;
}

/// 4. Labels: clusters numbered in increasing order of their smallest member index (`orig`: the
/// original index of each cell-sorted point).
ClusterResult cluster_labels(const std::vector<std::uint32_t>& orig,
                             const std::vector<std::uint8_t>& core,
                             std::vector<std::uint32_t> anchor, DisjointSets& sets) {
  const std::size_t n = orig.size();
  std::vector<std::uint32_t> first_member(n, kNone);  // per root, the smallest original index
  for (std::size_t k = 0; k < n; ++k) {
    if (anchor[k] == kNone) continue;
    anchor[k] = sets.find(anchor[k]);
    first_member[anchor[k]] = std::min(first_member[anchor[k]], orig[k]);
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> clusters;  // (smallest member, root)
  for (std::size_t k = 0; k < n; ++k)
    if (first_member[k] != kNone)
      clusters.emplace_back(first_member[k], static_cast<std::uint32_t>(k));
  std::sort(clusters.begin(), clusters.end());
  std::vector<std::uint32_t>& number = first_member;  // reused: root → cluster number
  for (std::size_t c = 0; c < clusters.size(); ++c)
    number[clusters[c].second] = static_cast<std::uint32_t>(c);
  ClusterResult out;
  out.label.assign(n, -1);
  out.core.assign(n, false);
  out.num_clusters = static_cast<int>(clusters.size());
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = orig[k];
    out.core[i] = core[k] != 0;
    if (anchor[k] != kNone) out.label[i] = static_cast<int>(number[anchor[k]]);
  }
  return out;
}

template <class State>
ClusterResult dbscan_grid(const std::vector<ClusterPoint>& points, const DbscanParams& params) {
  const Grid<State> g = build_grid<State>(points, params.eps);
  const std::vector<std::uint8_t> core = core_points(g, params);
  DisjointSets sets = join_cores(g, core, params);
  return cluster_labels(g.orig, core, anchors(g, core, params), sets);
}

bool valid_eps(double eps) { return eps > 0.0 && std::isfinite(eps * eps); }

}  // namespace

ClusterResult dbscan(const std::vector<ClusterPoint>& points, const DbscanParams& params) {
  assert(points.size() < kNone);
  assert(std::isfinite(params.phi) && params.phi >= 0.0);
  assert(std::all_of(points.begin(), points.end(),
                     [](const ClusterPoint& p) { return is_finite(p.r) && is_finite(p.v); }));
  if (!valid_eps(params.eps)) {
    // No neighbourhood (ε ≤ 0, NaN, or ε² overflowing): every point is noise.
    ClusterResult out;
    out.label.assign(points.size(), -1);
    out.core.assign(points.size(), false);
    return out;
  }
  return params.phi > 0.0 ? dbscan_grid<State4>(points, params)
                          : dbscan_grid<State2>(points, params);
}

Clusterer::Outcome DbscanClusterer::solve(const std::vector<ClusterPoint>& points, Budget) {
  // DBSCAN is exact and not interruptible (its cost is O(n · candidates per point)), so the budget
  // is not consulted; bad parameters or non-finite points give status `error` and all noise.
  Outcome out;
  const bool ok_points = std::all_of(points.begin(), points.end(), [](const ClusterPoint& p) {
    return is_finite(p.r) && is_finite(p.v);
  });
  if (!valid_eps(params_.eps) || !std::isfinite(params_.phi) || params_.phi < 0.0 || !ok_points ||
      points.size() >= kNone) {
    out.status = SolveStatus::error;
    out.result.label.assign(points.size(), -1);
    out.result.core.assign(points.size(), false);
    return out;
  }
  out.result = dbscan(points, params_);
  out.status = SolveStatus::optimal;
  return out;
}

}  // namespace stringnet
