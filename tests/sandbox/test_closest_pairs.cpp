// ClosestPairs: the running minimum of the squared distances over the ticks of random motions
// (small steps, jumps, points that become non-finite as captured attackers do, teams far apart
// that close in) equals a pass over every pair at every tick, exactly, with the list read on most
// ticks, and so does a bound that rises; closest2 (the pass through the grid) equals it too.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "stringnet/sandbox/closest_pairs.hpp"

using namespace stringnet;

namespace {

double all_pairs(const std::vector<AgentState>& a, const std::vector<AgentState>& b, bool same,
                 double below) {
  double m = below;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = same ? i + 1 : 0; j < b.size(); ++j)
      if (is_finite(a[i].r) && is_finite(b[j].r)) m = std::min(m, norm2(a[i].r - b[j].r));
  return m;
}

}  // namespace

TEST_CASE("ClosestPairs keeps the minimum of every pair over the ticks") {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), u01(0.0, 1.0);
  for (const bool same : {true, false}) {
    for (const double skin : {0.5, 4.0}) {
      std::vector<AgentState> a(120), b(90);
      // a near the origin, b 600 m away, closing at 2 m per tick.
      for (AgentState& s : a) s.r = Vec2{60.0 * unit(g), 60.0 * unit(g)};
      for (AgentState& s : b) s.r = Vec2{600.0 + 60.0 * unit(g), 60.0 * unit(g)};
      ClosestPairs pairs(skin);
      SpatialGrid grid;
      double m_list = 1e300, m_all = 1e300, m_grid = 1e300;
      int listed = 0;
      const int ticks = 400;
      for (int t = 0; t < ticks; ++t) {
        for (AgentState& s : a) s.r += 0.2 * Vec2{unit(g), unit(g)};
        for (AgentState& s : b) s.r += Vec2{-2.0, 0.0} + 0.2 * Vec2{unit(g), unit(g)};
        if (t % 50 == 25) a[static_cast<std::size_t>(t) % a.size()].r += Vec2{30.0, 0.0};  // a jump
        if (t == 300) a[7].r = {std::nan(""), std::nan("")};  // out of play from now on
        const std::vector<AgentState>& other = same ? a : b;
        m_list = pairs.update(a, other, same, m_list);
        m_all = all_pairs(a, other, same, m_all);
        m_grid = closest2(a, other, same, m_grid, grid);
        INFO("same " << same << ", skin " << skin << ", tick " << t);
        REQUIRE(m_list == m_all);
        REQUIRE(m_grid == m_all);
        listed += pairs.listed() ? 1 : 0;
      }
      // The list is what answers most ticks (else the test would not test it).
      CHECK(listed > ticks / 2);
      // A larger bound than the list was built for (not a running minimum) is answered exactly.
      const std::vector<AgentState>& other = same ? a : b;
      REQUIRE(pairs.update(a, other, same, 4.0 * m_all) == all_pairs(a, other, same, 4.0 * m_all));
    }
  }
}
