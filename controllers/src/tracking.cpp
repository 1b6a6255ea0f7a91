// Bounded finite-time tracking [T21 eq 17-18, Thm 3].
#include "stringnet/controllers/tracking.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include "stringnet/controllers/potentials.hpp"

namespace stringnet {
namespace {

/// The budget rule of both laws: the feed-forward first (clipped to u_max), then ū1 and ū2 scaled
/// down into what is left, so ‖u‖ ≤ ‖ff‖ + ū1 + ū2 ≤ u_max.
struct TrackingBudget {
  Vec2 ff;
  double u1, u2;
};
TrackingBudget split_budget(const Slot& slot, const TrackingGains& g, double drag, double u_max) {
  TrackingBudget b{saturate(tracking_feedforward(slot, drag), u_max), g.u1, g.u2};
  const double room = u_max - norm(b.ff);
  if (b.u1 + b.u2 > room) {
    const double s = std::max(room, 0.0) / (b.u1 + b.u2);
    b.u1 *= s;
    b.u2 *= s;
  }
  return b;
}

struct ErrorDerivatives {
  double V = 0.0;
  double Vdot = 0.0;
};

/// V and V̇ of T21 Thm 3 at the error (e, w) for the unsaturated closed loop
///   ė = w, ẇ = −k0(sig^α1(p) + sig^α2(w)), p = e + sig^{2−α2}(w)/(k0(2−α2)).
ErrorDerivatives lyapunov_rate(Vec2 e, Vec2 w, double k0, double a2, double q1, double q2) {
  const double a1 = a2 / (2.0 - a2);
  const double ap = (3.0 - a2) / (2.0 - a2);  // α2′
  const double app = 3.0 - a2;                // α2″
  const Vec2 p = tracking_surface(e, w, k0, a2);
  const Vec2 wd = -k0 * (sig(p, a1) + sig(w, a2));
  // ṗ = w + J(w) ẇ /(k0(2−α2)), J(w) = ∂sig^β/∂w = ‖w‖^{β−1}(I + (β−1) ŵŵᵀ), β = 2 − α2.
  const double b = 2.0 - a2;
  const double nw = norm(w);
  Vec2 Jwd;
  if (nw > 1e-300) {
    const Vec2 wh = w / nw;
    Jwd = std::pow(nw, b - 1.0) * (wd + (b - 1.0) * dot(wh, wd) * wh);
  }
  const Vec2 pd = w + Jwd / (k0 * (2.0 - a2));
  const double np = norm(p);
  const Vec2 grad_p = (np > 1e-300 ? std::pow(np, ap - 2.0) * p : Vec2{}) + q1 * w;
  const Vec2 grad_w = q1 * p + (nw > 1e-300 ? q2 * std::pow(nw, app - 2.0) * w : Vec2{});
  ErrorDerivatives out;
  out.V = std::pow(np, ap) / ap + q1 * dot(w, p) + q2 * std::pow(nw, app) / app;
  out.Vdot = dot(grad_p, pd) + dot(grad_w, wd);
  return out;
}

/// min over the orbit section of −V̇/V^β, or a value ≤ 0 when V or −V̇ is not positive somewhere.
double decay_constant(double k0, double a2, double q1, double q2, int ns, int npsi) {
  const double beta = 2.0 / (3.0 - a2);
  double c = std::numeric_limits<double>::infinity();
  for (int is = 0; is <= ns; ++is) {
    // Section of the dilation orbits: ‖p‖^{2/(2−α2)} + ‖ṽ‖² = 1 (a homogeneous unit circle),
    // parametrised as ‖p‖ = cos(s)^{2−α2}, ‖ṽ‖ = sin(s). Rotational symmetry fixes p on the x axis;
    // reflection symmetry restricts the angle of ṽ to [0, π].
    const double s = 0.5 * std::numbers::pi * is / ns;
    const double P = std::pow(std::cos(s), 2.0 - a2);
    const double Wm = std::sin(s);
    for (int ip = 0; ip <= npsi; ++ip) {
      const double psi = std::numbers::pi * ip / npsi;
      const Vec2 w = Wm * heading(psi);
      // Recover e from p: e = p − sig^{2−α2}(w)/(k0(2−α2)).
      const Vec2 e = Vec2{P, 0.0} - sig(w, 2.0 - a2) / (k0 * (2.0 - a2));
      const ErrorDerivatives d = lyapunov_rate(e, w, k0, a2, q1, q2);
      if (!(d.V > 0.0) || !(d.Vdot < 0.0)) return 0.0;
      c = std::min(c, -d.Vdot / std::pow(d.V, beta));
    }
  }
  return c;
}

/// The two channels with avoidance first: u_col takes what it needs of ū1 and the position
/// tracking term gets the rest (T21 adds them inside one saturation, where a large tracking
/// error can swamp the avoidance; T21 Thm 2 assumes ν large enough to dominate instead). While the
/// avoidance uses a fraction s of ū1, the velocity tracking term is scaled by 1 − s, so it does not
/// push back into the obstacle. With u_col = 0 this is exactly Ω_ū1(c_pos) + Ω_ū2(c_vel + c_drag).
Vec2 channels(Vec2 c_pos, Vec2 u_col, Vec2 c_vel, Vec2 c_drag, const TrackingBudget& b) {
  const Vec2 col = saturate(u_col, b.u1);
  const double used = b.u1 > 0 ? norm(col) / b.u1 : 1.0;
  return col + saturate(c_pos, b.u1 - norm(col)) + saturate((1.0 - used) * c_vel + c_drag, b.u2);
}

}  // namespace

double tracking_gain(double drag, double v_bar_d, double eta_bar, double alpha2) {
  assert(eta_bar < v_bar_d);
  // k0 = C_D v̄_d²/(v̄_d − η̄)^α2 [T21 Thm 3 proof]
  return drag * v_bar_d * v_bar_d / std::pow(v_bar_d - eta_bar, alpha2);
}

Vec2 tracking_surface(Vec2 r_err, Vec2 v_err, double k0, double alpha2) {
  // p = r̃ + sig^{2−α2}(ṽ)/(k0(2−α2)) [T21 eq 18]
  return r_err + sig(v_err, 2.0 - alpha2) / (k0 * (2.0 - alpha2));
}

Vec2 tracking_feedforward(const Slot& slot, double drag) {
  // η̇ + C_D‖η‖η: what the slot itself needs to move as it does under the drag.
  return slot.a + drag * norm(slot.v) * slot.v;
}

Vec2 finite_time_tracking(Vec2 r, Vec2 v, const Slot& slot, Vec2 u_col, const TrackingGains& g,
                          double drag, double u_max) {
  const Vec2 r_err = r - slot.r;  // r̃
  const Vec2 v_err = v - slot.v;  // ṽ
  const Vec2 p = tracking_surface(r_err, v_err, g.k0, g.alpha2);
  // Feed-forward, then the two separately saturated channels [T21 eq 17]. T21 puts the whole
  // drag C_D‖v‖v in the ū2 channel, which then cannot hold a slot faster than sqrt(ū2/C_D)
  // without a steady error; the slot's own drag C_D‖η‖η goes to the feed-forward instead and the
  // channel keeps C_D(‖v‖v − ‖η‖η). Unsaturated, the closed loop is T21's exactly.
  // The budget stays within u_max by construction (the MATLAB reference let feed-forward + ū1 + ū2
  // exceed ū_d, the authors' MATLAB code controlFiniteTimeTrajTracking.m).
  const TrackingBudget b = split_budget(slot, g, drag, u_max);
  return b.ff + channels(-g.k0 * sig(p, g.alpha1()), u_col, -g.k0 * sig(v_err, g.alpha2),
                         drag * (norm(v) * v - norm(slot.v) * slot.v), b);
}

Vec2 bounded_pd_tracking(Vec2 r, Vec2 v, const Slot& slot, Vec2 u_col, const TrackingGains& g,
                         double drag, double u_max) {
  const TrackingBudget b = split_budget(slot, g, drag, u_max);
  // T21 eq 19-21: Ω_ū1(−k1 r̃ + u_col) + Ω_ū2(−k2 ṽ + drag), with the slot's drag moved to the
  // feed-forward as in the finite-time law.
  return b.ff + channels(-g.k1 * (r - slot.r), u_col, -g.k2 * (v - slot.v),
                         drag * (norm(v) * v - norm(slot.v) * slot.v), b);
}

Vec2 slot_tracking(Vec2 r, Vec2 v, const Slot& slot, Vec2 u_col, const TrackingGains& g,
                   double drag, double u_max) {
  const double e = distance(r, slot.r);
  const double w = g.far > g.near ? blend(e, g.near, g.far) : (e <= g.near ? 1.0 : 0.0);
  if (w >= 1.0) return finite_time_tracking(r, v, slot, u_col, g, drag, u_max);
  if (w <= 0.0) return bounded_pd_tracking(r, v, slot, u_col, g, drag, u_max);
  return w * finite_time_tracking(r, v, slot, u_col, g, drag, u_max) +
         (1.0 - w) * bounded_pd_tracking(r, v, slot, u_col, g, drag, u_max);
}

bool tracking_unsaturated(Vec2 r, Vec2 v, const Slot& slot, const TrackingGains& g, double drag) {
  const Vec2 r_err = r - slot.r;
  const Vec2 v_err = v - slot.v;
  const Vec2 p = tracking_surface(r_err, v_err, g.k0, g.alpha2);
  const Vec2 c1 = -g.k0 * sig(p, g.alpha1());
  const Vec2 c2 = -g.k0 * sig(v_err, g.alpha2) + drag * (norm(v) * v - norm(slot.v) * slot.v);
  return norm(c1) <= g.u1 && norm(c2) <= g.u2;
}

double FiniteTimeLyapunov::V(Vec2 r_err, Vec2 v_err) const {
  return lyapunov_rate(r_err, v_err, k0, alpha2, q1, q2).V;
}

double FiniteTimeLyapunov::settling_time_bound(Vec2 r_err, Vec2 v_err) const {
  assert(valid);
  const double beta = 2.0 / (3.0 - alpha2);
  // T ≤ V(0)^{1−β}/(c(1−β)) [T21 Thm 3]
  return std::pow(V(r_err, v_err), 1.0 - beta) / (c * (1.0 - beta));
}

FiniteTimeLyapunov finite_time_lyapunov(double k0, double alpha2) {
  FiniteTimeLyapunov best;
  best.k0 = k0;
  best.alpha2 = alpha2;
  for (int i1 = 1; i1 < 20; ++i1) {
    const double q1 = 0.05 * i1;                                      // 0 < q1 < 1
    for (double q2 : {1.001, 1.01, 1.05, 1.2, 1.5, 2.0, 3.0, 5.0}) {  // q2 > 1
      const double c = decay_constant(k0, alpha2, q1, q2, 40, 20);
      if (c > best.c) {
        best.c = c;
        best.q1 = q1;
        best.q2 = q2;
      }
    }
  }
  if (best.c > 0.0) {
    // Refine on a finer grid. Going from 100×50 to 4000×2000 points moves the minimum by < 0.3 %
    // (k0 = 2.2 … 15, α2 = 0.9), so 10 % is kept as the margin for the resolution.
    best.c = 0.9 * decay_constant(k0, alpha2, best.q1, best.q2, 400, 200);
    best.valid = best.c > 0.0;
  }
  return best;
}

}  // namespace stringnet
