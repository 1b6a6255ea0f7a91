#include "stringnet/physics/barrier_side.hpp"

#include <algorithm>
#include <cassert>

namespace stringnet::physics {

BarrierSide barrier_side(const std::vector<Vec2>& p, Vec2 x) {
  assert(p.size() >= 2);
  BarrierSide best;
  std::size_t seg = 0;
  double t_best = 0.0;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    const Vec2 e = p[k + 1] - p[k];
    const double t = std::clamp(segment_param(x, p[k], p[k + 1]), 0.0, 1.0);
    const double d = distance(x, p[k] + t * e);
    if (d < best.distance) {
      best.distance = d;
      seg = k;
      t_best = t;
    }
  }
  const bool at_first_end = seg == 0 && t_best <= 0.0;
  const bool at_last_end = seg + 2 == p.size() && t_best >= 1.0;
  if (at_first_end || at_last_end) return best;
  Vec2 dir = unit(p[seg + 1] - p[seg]);
  if (t_best >= 1.0) dir = unit(dir + unit(p[seg + 2] - p[seg + 1]));
  if (t_best <= 0.0) dir = unit(dir + unit(p[seg] - p[seg - 1]));
  const Vec2 foot = p[seg] + t_best * (p[seg + 1] - p[seg]);
  best.side = cross(dir, x - foot) >= 0.0 ? 1 : -1;
  return best;
}

}  // namespace stringnet::physics
