// Blending, sig^α, the velocity loop, the W potential and the pairwise term [T21 eq 5-8].
#include "stringnet/controllers/potentials.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace stringnet {

Vec2 sig(Vec2 x, double alpha) {
  const double n = norm(x);
  if (n < 1e-300) return {};
  return x * std::pow(n, alpha - 1.0);
}

/// k of cruise_control [1/s]: unsaturated, the velocity error decays with the time constant
/// 1/k = 0.5 s, short against the seconds over which a desired velocity changes.
constexpr double kCruiseGain = 2.0;

Vec2 cruise_control(Vec2 v_des, Vec2 v, double drag, double u_max) {
  return saturate(kCruiseGain * (v_des - v) + drag * norm(v) * v, u_max);
}

double LogBarrierPotential::value(double R) const {
  if (R <= w0_ || R >= hi_) return std::numeric_limits<double>::infinity();
  const double X = (w2_ - w1_ * R) / (R - w0_);  // > 0 on (R_lo∞, R_hi∞)
  return std::log(X + 1.0 / X);
}

Vec2 pairwise_term(Vec2 rel_r, Vec2 rel_v, const LogBarrierPotential& W, const PairwiseGains& g) {
  const double R = norm(rel_r);
  const Vec2 n = R > kMinDirectionLength ? rel_r / R : Vec2{1.0, 0.0};
  // u_p = −ζ(v_ı − v_ȷ) − μ (r_ı − r_ȷ)/R · D(R) [T21 eq 8]
  return -g.zeta * rel_v - g.mu * W.clipped_derivative(R, g.nu) * n;
}

double wrap_angle(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a, two_pi);
  if (a <= -std::numbers::pi) a += two_pi;
  if (a > std::numbers::pi) a -= two_pi;
  return a;
}

}  // namespace stringnet
