#pragma once
// The bounded, finite-time convergent tracking law of T-RO 2021 eq 17-18, used by every defender
// in seeking, enclosing and herding (and at the end of gathering):
//   u = η̇ + Ω_ū1(−k0 sig^α1(p) + u_col) + Ω_ū2(−k0 sig^α2(ṽ) + C_D‖v‖v),
//   p = r̃ + sig^(2−α2)(ṽ)/(k0(2−α2)),  r̃ = r − ξ,  ṽ = v − η,  α1 = α2/(2−α2),
// with one change: the slot's own drag C_D‖η‖η is moved from the ū2 channel to the feed-forward,
//   u = (η̇ + C_D‖η‖η) + Ω_ū1(−k0 sig^α1(p) + u_col) + Ω_ū2(−k0 sig^α2(ṽ) + C_D(‖v‖v − ‖η‖η)),
// because T21's form cannot hold a slot moving faster than sqrt(ū2/C_D) (4.9 m/s with the
// reference budget, below the attackers' 6 m/s) without a steady error (docs/method.md). The
// bound is kept: ‖u‖ ≤ ‖η̇ + C_D‖η‖η‖ + ū1 + ū2 ≤ ū_d [T21 Assumption 4a]. Inside the unsaturated
// set both forms cancel the drag exactly and the error obeys the homogeneous system
//   ṙ̃ = ṽ,  ṽ̇ = −k0 (sig^α1(p) + sig^α2(ṽ)),
// which converges in finite time [T21 Thm 3; Bhat & Bernstein].
#include "stringnet/controllers/formations.hpp"
#include "stringnet/model/vec2.hpp"

namespace stringnet {

struct TrackingGains {
  double k0 = 1.0;      // k0 [T21 eq 17-18]
  double alpha2 = 0.9;  // α2 ∈ (0, 1) [T21 §V-A]
  double u1 = 7.5;      // ū1: bound of the position + avoidance channel [m/s²] [code umd1]
  double u2 = 5.0;      // ū2: bound of the velocity channel [m/s²] [code umd2]
  // The bounded PD law used far from the slot (T21 eq 19-21) and the blend between the two.
  double k1 = 1.5;    // position gain of the PD law [1/s²] [code k_DDesr]
  double k2 = 1.0;    // velocity gain of the PD law [1/s] [code k_DDesv]
  double near = 2.0;  // ‖r̃‖ below which the finite-time law acts alone [m]
  double far = 4.0;   // ‖r̃‖ above which the PD law acts alone [m]
  double alpha1() const { return alpha2 / (2.0 - alpha2); }  // α1 = α2/(2 − α2) [T21 Thm 3]
};

/// k0 = C_D v̄_d²/(v̄_d − η̄)^α2 [T21 Thm 3 proof]: the smallest gain for which the velocity term
/// k0‖ṽ‖^α2 can still overcome the drag at the speed bound while the slot moves at ≤ η̄ < v̄_d.
double tracking_gain(double drag, double v_bar_d, double eta_bar, double alpha2);

/// p = r̃ + sig^(2−α2)(ṽ)/(k0(2−α2)).
Vec2 tracking_surface(Vec2 r_err, Vec2 v_err, double k0, double alpha2);

/// The feed-forward η̇ + C_D‖η‖η of a slot.
/// In both laws below the avoidance term u_col has priority inside the ū1 channel (the tracking
/// term gets what it leaves), and the velocity tracking term is attenuated while it acts; with
/// u_col = 0 the laws are exactly as written.
Vec2 tracking_feedforward(const Slot& slot, double drag);

/// The law of T21 eq 17-18 (with the feed-forward above) for a defender at (r, v) tracking
/// `slot`, with the avoidance term u_col added in the position channel. ‖u‖ ≤ u_max always holds:
/// when ‖η̇‖ + ū1 + ū2 would exceed u_max, ū1 and ū2 are scaled down (and the feed-forward is
/// clipped to u_max in the degenerate case).
Vec2 finite_time_tracking(Vec2 r, Vec2 v, const Slot& slot, Vec2 u_col, const TrackingGains& g,
                          double drag, double u_max);

/// The bounded PD law of T21 eq 19-21 (enclosing), with the same feed-forward and budget rule:
///   u = (η̇ + C_D‖η‖η) + Ω_ū1(−k1 r̃ + u_col) + Ω_ū2(−k2 ṽ + C_D(‖v‖v − ‖η‖η)).
/// Far from the slot it closes at up to ū1/k2 relative to it.
Vec2 bounded_pd_tracking(Vec2 r, Vec2 v, const Slot& slot, Vec2 u_col, const TrackingGains& g,
                         double drag, double u_max);

/// What the defenders use: the finite-time law of T21 eq 17-18 within `near` of the slot, the
/// bounded PD law of eq 19-21 beyond `far`, blended with σ(‖r̃‖; near, far) in between (a convex
/// combination, so ‖u‖ ≤ u_max still holds). Far from its slot the finite-time law only closes
/// at (ū1/k0)^{1/α2} relative to it (its position channel saturates at ū1 while its velocity
/// channel already cancels it at that speed): 0.3–1.3 m/s with the gains of Thm 3, far too slow
/// after the jumps of the slots between phases (docs/method.md).
Vec2 slot_tracking(Vec2 r, Vec2 v, const Slot& slot, Vec2 u_col, const TrackingGains& g,
                   double drag, double u_max);

/// True when neither channel saturates at this state (the set H of T21 Thm 3, with the velocity
/// channel's own condition added since the bound below assumes exact drag cancellation).
bool tracking_unsaturated(Vec2 r, Vec2 v, const Slot& slot, const TrackingGains& g, double drag);

/// The homogeneous Lyapunov function of T21 Thm 3,
///   V = ‖p‖^{α2′}/α2′ + q1 ṽᵀp + q2 ‖ṽ‖^{α2″}/α2″,  α2′ = (3−α2)/(2−α2), α2″ = 3 − α2,
/// and its decay constant c in V̇ ≤ −c V^{2/(3−α2)} along the unsaturated error system.
/// T21 does not print q1, q2 or c. They are computed here: V and V̇ are homogeneous (degrees 3−α2
/// and 2 for the dilation (r̃, ṽ) ↦ (λ^{2−α2} r̃, λ ṽ)), so c = min of −V̇/V^{2/(3−α2)} over one
/// section of the dilation orbits, a 2-D set (‖p‖, ‖ṽ‖ on a homogeneous unit circle, and the angle
/// between p and ṽ). It is evaluated on a grid, the (q1, q2) of a small search grid with the
/// largest c are kept, and c is reduced by 10 % as a margin for the grid's resolution.
struct FiniteTimeLyapunov {
  double alpha2 = 0.9;
  double k0 = 1.0;
  double q1 = 0.5;  // 0 < q1 < 1
  double q2 = 2.0;  // q2 > 1
  double c = 0.0;   // decay constant (0 when no valid (q1, q2) was found)
  bool valid = false;
  double V(Vec2 r_err, Vec2 v_err) const;
  /// T ≤ V(0)^{1−β}/(c(1−β)), β = 2/(3−α2) [T21 Thm 3], for an initial error whose trajectory
  /// stays in the unsaturated set.
  double settling_time_bound(Vec2 r_err, Vec2 v_err) const;
};
FiniteTimeLyapunov finite_time_lyapunov(double k0, double alpha2);

}  // namespace stringnet
