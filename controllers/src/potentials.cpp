// Blending, sig^α, the W potential and the pairwise term [T21 eq 5-8].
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

double blend(double R, double R_lo, double R_hi) {
  assert(R_lo < R_hi);
  if (R <= R_lo) return 1.0;
  if (R >= R_hi) return 0.0;
  // A R³ + B R² + C R + D [C19 eq 1] equals 1 − 3s² + 2s³ with s = (R − R_lo)/(R_hi − R_lo);
  // the latter form is used because it does not lose digits when R_lo, R_hi are large.
  const double s = (R - R_lo) / (R_hi - R_lo);
  return 1.0 - s * s * (3.0 - 2.0 * s);
}

LogBarrierPotential::LogBarrierPotential(double R_lo_inf, double R_rest, double R_hi_inf)
    : w0_(R_lo_inf), rest_(R_rest), hi_(R_hi_inf) {
  assert(R_lo_inf < R_rest && R_rest < R_hi_inf);
  // T21 Def. 1: w0 = R_lo∞, w1 = (R̆ − R_lo∞)/(R_hi∞ − R̆), w2 = w1 R_hi∞.
  w1_ = (R_rest - R_lo_inf) / (R_hi_inf - R_rest);
  w2_ = w1_ * R_hi_inf;
}

double LogBarrierPotential::value(double R) const {
  if (R <= w0_ || R >= hi_) return std::numeric_limits<double>::infinity();
  const double X = (w2_ - w1_ * R) / (R - w0_);  // > 0 on (R_lo∞, R_hi∞)
  return std::log(X + 1.0 / X);
}

double LogBarrierPotential::derivative(double R) const {
  if (R <= w0_) return -std::numeric_limits<double>::infinity();
  if (R >= hi_) return std::numeric_limits<double>::infinity();
  const double X = (w2_ - w1_ * R) / (R - w0_);
  const double dX = (w1_ * w0_ - w2_) / ((R - w0_) * (R - w0_));  // < 0
  // d/dR ln(X + 1/X) = (X² − 1)/(X(X² + 1))·dX/dR; equals T21's printed form
  // −(w2 − w1 w0) K1 / ((w0 − R)(w1 R − w2) K2).
  return (X * X - 1.0) / (X * (X * X + 1.0)) * dX;
}

double LogBarrierPotential::clipped_derivative(double R, double nu) const {
  // T21 eq 8: D = −ν below R_lo^ν, +ν above R_hi^ν, ∂W/∂R in between.
  return std::clamp(derivative(R), -nu, nu);
}

Vec2 pairwise_term(Vec2 rel_r, Vec2 rel_v, const LogBarrierPotential& W, const PairwiseGains& g) {
  const double R = norm(rel_r);
  const Vec2 n = R > 1e-12 ? rel_r / R : Vec2{1.0, 0.0};
  // u_p = −ζ(v_ı − v_ȷ) − μ (r_ı − r_ȷ)/R · D(R) [T21 eq 8]
  return -g.zeta * rel_v - g.mu * W.clipped_derivative(R, g.nu) * n;
}

Vec2 avoidance_term(Vec2 rel_r, Vec2 rel_v, const AvoidanceBand& band) {
  const double R = norm(rel_r);
  if (R >= band.R_hi) return {};
  const double s = blend(R, band.R_lo, band.R_hi);
  const Vec2 n = R > 1e-12 ? rel_r / R : Vec2{1.0, 0.0};
  const LogBarrierPotential W(band.R_contact, band.R_hi, 2.0 * band.R_hi);
  // Gradient part of T21 eq 8 (repulsive on the whole band since R̆ = R_hi) ...
  Vec2 u = -band.gains.mu * W.clipped_derivative(R, band.gains.nu) * n;
  // ... and damping of the closing speed only (eq 8 damps the whole relative velocity, which
  // would also brake agents that are sliding past or moving apart; docs/method.md).
  const double closing = dot(rel_v, n);
  if (closing < 0.0) u -= band.gains.zeta * closing * n;
  return s * u;
}

double wrap_angle(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a, two_pi);
  if (a <= -std::numbers::pi) a += two_pi;
  if (a > std::numbers::pi) a -= two_pi;
  return a;
}

}  // namespace stringnet
