#pragma once
// Building blocks of the bounded control laws of StringNet herding: the saturation Ω [T21 eq 6],
// the C¹ blending function σ [T21 eq 5, coefficients from C19 eq 1], the fractional power sig^α,
// the drag-compensated velocity loop, the log-barrier potential W and the pairwise avoidance term
// u_p [T21 Def. 1, eq 7-8].
#include <algorithm>
#include <cassert>
#include <limits>

#include "stringnet/model/vec2.hpp"

namespace stringnet {

// Ω_ū(g) = min(‖g‖, ū)·g/‖g‖ [T21 eq 6] is `saturate` in stringnet/model/vec2.hpp. It returns g
// unchanged when ‖g‖ ≤ ū, so Ω(0) = 0 (the authors' MATLAB code divides by ‖g‖ unguarded and
// gives NaN there).

/// sig^α(x) = x‖x‖^(α−1) [T21 §II notation]; sig^α(0) = 0 for α > 0.
Vec2 sig(Vec2 x, double alpha);

/// The velocity loop of the plain and pushing attackers and of an interceptor's pursuit:
/// u = Ω_ū(k (v_des − v) + C_D‖v‖v), k = 2 /s, with drag compensation, saturated at ū [m/s²].
Vec2 cruise_control(Vec2 v_des, Vec2 v, double drag, double u_max);

/// σ(R) over the doublet (R_lo, R_hi) [T21 eq 5; C19 eq 1]: 1 for R ≤ R_lo, 0 for R ≥ R_hi and the
/// cubic A R³ + B R² + C R + D in between, with zero slope at both ends. Defined with non-strict
/// inequalities at the ends (the strict inequalities of the authors' MATLAB code leave σ stale at
/// R = R_lo exactly, docs/method.md).
/// Requires R_lo < R_hi.
inline double blend(double R, double R_lo, double R_hi);

/// The potential W of T21 Def. 1 / eq 7, defined on (R_lo∞, R_hi∞) with its minimum ln 2 at R̆.
///   w0 = R_lo∞, w1 = (R̆ − R_lo∞)/(R_hi∞ − R̆), w2 = w1·R_hi∞,
///   W(R) = ln(X + 1/X), X = (w2 − w1 R)/(R − w0).
/// The paper prints X = (w1 R − w2)/(R − w0), which is negative on the interval; the sign inside is
/// corrected here (same function, same derivative as printed) [T21 eq 7].
class LogBarrierPotential {
 public:
  /// Requires R_lo_inf < R_rest < R_hi_inf.
  LogBarrierPotential(double R_lo_inf, double R_rest, double R_hi_inf);
  double value(double R) const;       // W(R); +∞ outside the open interval
  double derivative(double R) const;  // ∂W/∂R: < 0 below R̆ (repulsive), > 0 above (attractive)
  /// D(R) of T21 eq 8: ∂W/∂R clipped to [−ν, ν] (ν replaces the infinite gradient at the ends).
  double clipped_derivative(double R, double nu) const;
  double rest() const { return rest_; }

 private:
  double w0_, w1_, w2_, rest_, hi_;
};

/// Gains of the pairwise term of T21 eq 8.
struct PairwiseGains {
  double zeta = 0.5;  // ζ, relative-velocity damping [1/s]
  double mu = 1.0;    // μ, gradient gain [m/s²]
  double nu = 10.0;   // ν, clip of ∂W/∂R (so the gradient part is at most μν)
};

/// u_p = −ζ(v_ı − v_ȷ) − μ (r_ı − r_ȷ)/R · D(R) [T21 eq 8], for agent ı with respect to object ȷ
/// at relative position rel_r = r_ı − r_ȷ and relative velocity rel_v = v_ı − v_ȷ.
Vec2 pairwise_term(Vec2 rel_r, Vec2 rel_v, const LogBarrierPotential& W, const PairwiseGains& g);

/// A repulsive avoidance band: σ(R; R_lo, R_hi)·u_p with the rest distance of W at R_hi, so the
/// blended term only ever repels (as the attacker–defender term of C19 eq 10). Below R_lo it is
/// fully on. Used for defender–defender, defender–other-net and centre–area avoidance.
struct AvoidanceBand {
  double R_contact = 1.0;  // R_lo∞: the distance W blows up at (e.g. 2ρ_d) [m]
  double R_lo = 3.0;       // σ = 1 below [m]
  double R_hi = 6.0;       // σ = 0 above; also W's rest distance R̆ [m]
  PairwiseGains gains;
};

/// σ(R)·u_p for the band; zero when R ≥ R_hi. The damping is applied only to the approaching part
/// of the relative velocity, so the band never slows down agents that are moving apart.
inline Vec2 avoidance_term(Vec2 rel_r, Vec2 rel_v, const AvoidanceBand& band);

/// True when p is more than `range` away, along x or along y, from the axis-aligned box of the
/// segment [a, b]: then it is more than `range` from every point of the segment. Lets the loops
/// over strings skip the projection for terms that vanish beyond a range (pass the range plus a
/// slack, kCullSlack, that covers the rounding of the projection, so a skipped term was exactly
/// zero).
inline bool outside_segment_box(Vec2 p, Vec2 a, Vec2 b, double range) {
  const double x_lo = a.x < b.x ? a.x : b.x, x_hi = a.x < b.x ? b.x : a.x;
  const double y_lo = a.y < b.y ? a.y : b.y, y_hi = a.y < b.y ? b.y : a.y;
  return p.x < x_lo - range || p.x > x_hi + range || p.y < y_lo - range || p.y > y_hi + range;
}

/// Slack added to a range before culling with it [m]: far above the rounding of a projection at
/// the coordinates used here (≈1e-12 m at 10 km), far below any physical distance.
inline constexpr double kCullSlack = 1e-6;

/// Below this distance [m] two points have no direction between them: the pairwise terms use a
/// fixed unit vector instead of dividing by it (coincident agents; far below any physical gap).
inline constexpr double kMinDirectionLength = 1e-12;

/// The upper end R_hi∞ of a pairwise term's potential W, as a multiple of the range beyond which
/// σ turns the term off: W stays finite wherever the term acts, and only its repulsive side (its
/// shape set by R_hi∞ through w1 [T21 Def. 1]) is used.
inline constexpr double kPotentialSpan = 2.0;

/// Wraps an angle to (−π, π].
double wrap_angle(double a);

// --- inline definitions: σ, ∂W/∂R and the avoidance band run for every agent pair and string
// every tick, so they are inlined into the controllers' loops.

inline double blend(double R, double R_lo, double R_hi) {
  assert(R_lo < R_hi);
  if (R <= R_lo) return 1.0;
  if (R >= R_hi) return 0.0;
  // A R³ + B R² + C R + D [C19 eq 1] equals 1 − 3s² + 2s³ with s = (R − R_lo)/(R_hi − R_lo);
  // the latter form is used because it does not lose digits when R_lo, R_hi are large.
  const double s = (R - R_lo) / (R_hi - R_lo);
  return 1.0 - s * s * (3.0 - 2.0 * s);
}

inline LogBarrierPotential::LogBarrierPotential(double R_lo_inf, double R_rest, double R_hi_inf)
    : w0_(R_lo_inf), rest_(R_rest), hi_(R_hi_inf) {
  assert(R_lo_inf < R_rest && R_rest < R_hi_inf);
  // T21 Def. 1: w0 = R_lo∞, w1 = (R̆ − R_lo∞)/(R_hi∞ − R̆), w2 = w1 R_hi∞.
  w1_ = (R_rest - R_lo_inf) / (R_hi_inf - R_rest);
  w2_ = w1_ * R_hi_inf;
}

inline double LogBarrierPotential::derivative(double R) const {
  if (R <= w0_) return -std::numeric_limits<double>::infinity();
  if (R >= hi_) return std::numeric_limits<double>::infinity();
  const double X = (w2_ - w1_ * R) / (R - w0_);
  const double dX = (w1_ * w0_ - w2_) / ((R - w0_) * (R - w0_));  // < 0
  // d/dR ln(X + 1/X) = (X² − 1)/(X(X² + 1))·dX/dR; equals T21's printed form
  // −(w2 − w1 w0) K1 / ((w0 − R)(w1 R − w2) K2).
  return (X * X - 1.0) / (X * (X * X + 1.0)) * dX;
}

inline double LogBarrierPotential::clipped_derivative(double R, double nu) const {
  // T21 eq 8: D = −ν below R_lo^ν, +ν above R_hi^ν, ∂W/∂R in between.
  return std::clamp(derivative(R), -nu, nu);
}

[[gnu::always_inline]] inline Vec2 avoidance_term(Vec2 rel_r, Vec2 rel_v,
                                                  const AvoidanceBand& band) {
  const double R = norm(rel_r);
  if (R >= band.R_hi) return {};
  const double s = blend(R, band.R_lo, band.R_hi);
  const Vec2 n = R > kMinDirectionLength ? rel_r / R : Vec2{1.0, 0.0};
  const LogBarrierPotential W(band.R_contact, band.R_hi, kPotentialSpan * band.R_hi);
  // Gradient part of T21 eq 8 (repulsive on the whole band since R̆ = R_hi) ...
  Vec2 u = -band.gains.mu * W.clipped_derivative(R, band.gains.nu) * n;
  // ... and damping of the closing speed only (eq 8 damps the whole relative velocity, which
  // would also brake agents that are sliding past or moving apart; docs/method.md).
  const double closing = dot(rel_v, n);
  if (closing < 0.0) u -= band.gains.zeta * closing * n;
  return s * u;
}

}  // namespace stringnet
