// The loop's smallest distances between agents (stringnet/sandbox/closest_pairs.hpp).
#include "stringnet/sandbox/closest_pairs.hpp"

#include <algorithm>
#include <cmath>

namespace stringnet {

double closest2(const std::vector<AgentState>& a, const std::vector<AgentState>& b, bool same,
                double below, SpatialGrid& grid) {
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  double span_b = 0.0;  // the extent of b
  for (const auto* team : {&b, &a}) {
    for (const AgentState& s : *team)
      if (is_finite(s.r)) {
        lo = {std::min(lo.x, s.r.x), std::min(lo.y, s.r.y)};
        hi = {std::max(hi.x, s.r.x), std::max(hi.y, s.r.y)};
      }
    if (team == &b) span_b = lo.x > hi.x ? 0.0 : std::max(hi.x - lo.x, hi.y - lo.y);
  }
  if (lo.x > hi.x) return below;
  // The range √m (with a margin over the rounding of √), at most the extent of a and b: then every
  // point of b is a candidate of every query.
  const double span = std::max(hi.x - lo.x, hi.y - lo.y);
  auto range = [&](double m) { return std::min(std::sqrt(m) * (1.0 + 1e-9) + 1e-9, span + 1.0); };
  // Cells of the range, or finer when b is sparse (about one point of b per cell of its extent):
  // while a and b are far apart, a query then lists only the points of b in the part of its box
  // that b occupies.
  const double r0 = range(below);
  const double sparse = span_b / std::sqrt(static_cast<double>(std::max<std::size_t>(b.size(), 1)));
  grid.reset(std::min(r0, std::max(sparse, 1e-3 * r0)));
  for (std::size_t j = 0; j < b.size(); ++j)
    if (is_finite(b[j].r)) grid.insert(static_cast<int>(j), b[j].r);
  grid.finish();
  double m = below;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec2 p = a[i].r;
    if (!is_finite(p)) continue;
    const double r = range(m);
    for (const int j : grid.candidates(p - Vec2{r, r}, p + Vec2{r, r}))
      if (!same || static_cast<std::size_t>(j) > i)
        m = std::min(m, norm2(p - b[static_cast<std::size_t>(j)].r));
  }
  return m;
}

double ClosestPairs::moved(const std::vector<AgentState>& team, const std::vector<Vec2>& ref,
                           double& big) {
  if (team.size() != ref.size()) return HUGE_VAL;
  double d2 = 0.0;
  for (std::size_t i = 0; i < team.size(); ++i) {
    const Vec2 p = team[i].r, q = ref[i];
    if (is_finite(p) != is_finite(q)) return HUGE_VAL;
    if (!is_finite(p)) continue;
    d2 = std::max(d2, norm2(p - q));
    big = std::max({big, std::abs(p.x), std::abs(p.y)});
  }
  return std::sqrt(d2);
}

bool ClosestPairs::build(const std::vector<AgentState>& a, const std::vector<AgentState>& b,
                         bool same, double below) {
  pairs_.clear();
  // ρ with a margin over the roundings of √ and of the squared distances compared with ρ².
  const double rho = std::sqrt(below) * (1.0 + 1e-9) + 1e-9 + skin_;
  const double rho2 = rho * rho * (1.0 + 1e-9);
  const std::size_t cap = kPairsPerPoint * (a.size() + (same ? 0 : b.size()));
  grid_.reset(rho);
  for (std::size_t j = 0; j < b.size(); ++j)
    if (is_finite(b[j].r)) grid_.insert(static_cast<int>(j), b[j].r);
  grid_.finish();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec2 p = a[i].r;
    if (!is_finite(p)) continue;
    for (const int j : grid_.candidates(p - Vec2{rho, rho}, p + Vec2{rho, rho})) {
      if (same && static_cast<std::size_t>(j) <= i) continue;
      if (norm2(p - b[static_cast<std::size_t>(j)].r) > rho2) continue;
      if (pairs_.size() == cap) {
        pairs_.clear();
        return false;
      }
      pairs_.emplace_back(static_cast<int>(i), j);
    }
  }
  built_below_ = below;
  ref_a_.resize(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) ref_a_[i] = a[i].r;
  ref_b_.resize(same ? 0 : b.size());  // within one team, update() reads ref_a_ alone
  for (std::size_t j = 0; j < ref_b_.size(); ++j) ref_b_[j] = b[j].r;
  return true;
}

double ClosestPairs::update(const std::vector<AgentState>& a, const std::vector<AgentState>& b,
                            bool same, double below) {
  listed_ = false;
  if (valid_) {
    double big = 0.0;
    const double d_a = moved(a, ref_a_, big);
    const double d_b = same ? d_a : moved(b, ref_b_, big);
    // The motions are computed with roundings of a few 1e-16 of the coordinates: the margin
    // 1e-12 of the largest keeps the comparison on the safe side.
    valid_ = d_a + d_b + 1e-12 * big + 1e-9 < skin_ && below <= built_below_;
  }
  if (!valid_ && below < retry_below_) {
    valid_ = build(a, b, same, below);
    if (!valid_) retry_below_ = below / 4.0;
  }
  if (!valid_) return closest2(a, b, same, below, grid_);
  listed_ = true;
  double m = below;
  for (const auto& [i, j] : pairs_)
    m = std::min(m, norm2(a[static_cast<std::size_t>(i)].r - b[static_cast<std::size_t>(j)].r));
  return m;
}

}  // namespace stringnet
