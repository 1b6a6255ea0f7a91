// The bound of the loop's crossing test: how far from a string an attacker can be when it
// changes side of it in one step (sandbox/src/simulation.cpp, check_invariants).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "stringnet/model/vec2.hpp"

namespace stringnet {

/// How far from the segment [a0, b0] an attacker's position before the step can be when it
/// changes side of the string in the step (inside its span at both times), for string ends that
/// move at most δ = max(‖a1 − a0‖, ‖b1 − b0‖) and attackers that move at most `moved`; ∞ when
/// that is not bounded (2δ ≥ ‖b0 − a0‖, or a motion that is not finite). With f_t(p) =
/// (b_t − a_t) × (p − a_t) and L = ‖b0 − a0‖: a change of sign needs |f0(p0)| ≤ |f1(p1) − f0(p0)|
/// ≤ L·moved + L·δ + 2δ‖p1 − a1‖, and ‖p1 − a1‖ ≤ moved + L + d + δ for p0 at the distance d
/// from the segment within its span, so d (1 − 2δ/L) ≤ moved + 3δ + 2δ(moved + δ)/L.
inline double crossing_reach(Vec2 a0, Vec2 b0, Vec2 a1, Vec2 b1, double moved) {
  const double L = distance(a0, b0);
  const double delta = std::max(distance(a0, a1), distance(b0, b1));
  if (!(2.0 * delta < L) || !std::isfinite(moved)) return std::numeric_limits<double>::infinity();
  const double q = 2.0 * delta / L;
  return (moved + 3.0 * delta + q * (moved + delta)) / (1.0 - q);
}

}  // namespace stringnet
