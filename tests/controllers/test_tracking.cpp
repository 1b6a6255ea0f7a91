// The bounded finite-time tracking law [T21 eq 17-18] and its convergence bound [T21 Thm 3].
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "stringnet/controllers/min_time.hpp"
#include "stringnet/controllers/tracking.hpp"

using namespace stringnet;

namespace {

constexpr double cd = 0.2, u_d = 22.14;

/// ṙ = v, v̇ = u − C_D‖v‖v, RK4 with u held over the step.
void rk4(Vec2& r, Vec2& v, Vec2 u, double dt) {
  auto acc = [&](Vec2 w) { return u - cd * norm(w) * w; };
  const Vec2 k1r = v, k1v = acc(v);
  const Vec2 k2r = v + 0.5 * dt * k1v, k2v = acc(v + 0.5 * dt * k1v);
  const Vec2 k3r = v + 0.5 * dt * k2v, k3v = acc(v + 0.5 * dt * k2v);
  const Vec2 k4r = v + dt * k3v, k4v = acc(v + dt * k3v);
  r += (dt / 6) * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
  v += (dt / 6) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

/// A slot moving on a circle of radius R at angular speed w.
Slot circle_motion(double t, Vec2 c, double R, double w) {
  const Vec2 e = heading(w * t);
  return {c + R * e, R * w * perp(e), -R * w * w * e};
}

struct RunResult {
  double max_u = 0.0;
  double t_converged = -1.0;  // first time after which the error stays below the tolerance
  double final_err = 0.0;
  bool left_unsaturated = false;
};

using Law = Vec2 (*)(Vec2, Vec2, const Slot&, Vec2, const TrackingGains&, double, double);

RunResult run(Vec2 r, Vec2 v, const std::function<Slot(double)>& slot, const TrackingGains& k,
              double t_end, double dt, double tol_r, double tol_v, Law law = finite_time_tracking) {
  RunResult out;
  bool inside = false;
  const long steps = std::lround(t_end / dt);
  for (long step = 0; step < steps; ++step) {
    const double t = static_cast<double>(step) * dt;
    const Slot s = slot(t);
    out.final_err = distance(r, s.r);
    if (!tracking_unsaturated(r, v, s, k, cd)) out.left_unsaturated = true;
    const Vec2 u = law(r, v, s, {}, k, cd, u_d);
    out.max_u = std::max(out.max_u, norm(u));
    const bool ok = distance(r, s.r) < tol_r && distance(v, s.v) < tol_v;
    if (ok && !inside) out.t_converged = t;
    if (!ok) out.t_converged = -1.0;
    inside = ok;
    rk4(r, v, u, dt);
  }
  return out;
}

/// The gains of the seeking law on the paper's defenders: α2 = 0.9, k0 from T21 Thm 3 for a
/// slot speed bound of 6 m/s, budgets ū1 = 7.3, ū2 = 4.9 m/s².
TrackingGains paper_gains() {
  TrackingGains k;
  k.alpha2 = 0.9;
  k.k0 = tracking_gain(cd, terminal_speed(u_d, cd), 6.0, k.alpha2);
  k.u1 = 7.3;
  k.u2 = 4.9;
  return k;
}

}  // namespace

TEST_CASE("tracking law drives a defender onto a moving slot and holds it, with ||u|| <= u_d",
          "[controllers]") {
  const TrackingGains k = paper_gains();
  // The slot circles at 6 m/s (v̄_a) with η̇ = 6²/150 = 0.24 m/s².
  auto slot = [](double t) { return circle_motion(t, {0, 0}, 150.0, 6.0 / 150.0); };
  // The finite-time law alone (T21 eq 17-18) from moderate errors ...
  for (Vec2 dr : {Vec2{20, 0}, Vec2{-10, 15}}) {
    for (Vec2 dv : {Vec2{0, 0}, Vec2{-3, 2}}) {
      const Slot s0 = slot(0.0);
      const RunResult res = run(s0.r + dr, s0.v + dv, slot, k, 150.0, 0.01, 1e-3, 1e-3);
      INFO("finite-time law, error " << dr.x << "," << dr.y);
      CHECK(res.max_u <= u_d + 1e-9);
      CHECK(res.t_converged >= 0.0);  // reached and held to the end
      CHECK(res.final_err < 1e-3);
    }
  }
  // ... and the blended tracker the defenders use from large ones.
  for (Vec2 r0 : {Vec2{150, 0}, Vec2{-200, 50}, Vec2{400, -300}}) {
    for (Vec2 v0 : {Vec2{0, 0}, Vec2{-8, 3}}) {
      const RunResult res = run(r0, v0, slot, k, 250.0, 0.01, 1e-3, 1e-3, slot_tracking);
      INFO("blended law, r0 " << r0.x << "," << r0.y << " v0 " << v0.x << "," << v0.y);
      CHECK(res.max_u <= u_d + 1e-9);
      CHECK(res.t_converged >= 0.0);
      CHECK(res.t_converged < 150.0);
      CHECK(res.final_err < 1e-3);
    }
  }
}

TEST_CASE("far from its slot the finite-time law closes at (u1/k0)^(1/alpha2)", "[controllers]") {
  // The reason for blending to the bounded PD law far from the slot (docs/method.md): behind a
  // slot that moves at 6 m/s, the position channel saturates at ū1 and the velocity channel
  // cancels it once k0‖ṽ‖^α2 = ū1.
  TrackingGains k;
  k.k0 = 5.7;
  k.u1 = 7.3;
  k.u2 = 4.9;
  auto slot = [](double t) { return Slot{{6.0 * t, 0}, {6.0, 0}, {}}; };
  Vec2 r{-300, 0}, v{6, 0};
  double t = 0;
  for (int i = 0; i < 4000; ++i, t += 0.01)
    rk4(r, v, finite_time_tracking(r, v, slot(t), {}, k, cd, u_d), 0.01);
  CHECK(norm(v - slot(t).v) == Approx(std::pow(k.u1 / k.k0, 1.0 / k.alpha2)).epsilon(0.02));
  Vec2 r2{-300, 0}, v2{6, 0};
  t = 0;
  for (int i = 0; i < 4000; ++i, t += 0.01)
    rk4(r2, v2, slot_tracking(r2, v2, slot(t), {}, k, cd, u_d), 0.01);
  CHECK(norm(v2 - slot(t).v) > 3.0);  // the bounded PD law closes much faster
}

TEST_CASE("tracking law keeps ||u|| <= u_d even when the feed-forward is large", "[controllers]") {
  TrackingGains k;
  k.k0 = 3.0;
  k.u1 = 12.0;
  k.u2 = 9.0;
  const Slot s{{100, 0}, {5, 0}, {15, 10}};  // ‖η̇‖ + ū1 + ū2 > ū_d
  for (Vec2 v : {Vec2{0, 0}, Vec2{10, 0}, Vec2{-10, 2}}) {
    const Vec2 u = finite_time_tracking({0, 0}, v, s, {50, 50}, k, cd, u_d);
    CHECK(norm(u) <= u_d + 1e-9);
  }
}

TEST_CASE("tracking convergence time stays within the T-RO 2021 Theorem 3 bound", "[controllers]") {
  // Inside the unsaturated set the closed loop is the homogeneous system of Thm 3 and
  // T ≤ V(0)^{1−β}/(c(1−β)), β = 2/(3 − α2). c is computed from V (tracking.hpp).
  const TrackingGains k = paper_gains();
  const FiniteTimeLyapunov L = finite_time_lyapunov(k.k0, k.alpha2);
  REQUIRE(L.valid);
  CHECK(L.q1 > 0.0);
  CHECK(L.q1 < 1.0);
  CHECK(L.q2 > 1.0);
  // A slow slot (2 m/s, so that drag compensation leaves the velocity channel unsaturated).
  auto slot = [](double t) { return circle_motion(t, {0, 0}, 50.0, 0.04); };
  const Slot s0 = slot(0.0);
  struct Case {
    Vec2 dr, dv;
  };
  for (Case c : {Case{{0.5, 0}, {0, 0}}, Case{{0, -0.8}, {0, 0}}, Case{{0.3, 0.3}, {0.1, -0.1}},
                 Case{{-0.2, 0.1}, {0.3, 0.2}}, Case{{0.05, 0}, {0, 0.05}}}) {
    const Vec2 r0 = s0.r + c.dr, v0 = s0.v + c.dv;
    INFO("error " << c.dr.x << "," << c.dr.y << " / " << c.dv.x << "," << c.dv.y);
    REQUIRE(tracking_unsaturated(r0, v0, s0, k, cd));
    const double bound = L.settling_time_bound(c.dr, c.dv);
    const RunResult res = run(r0, v0, slot, k, bound + 5.0, 1e-4, 1e-4, 1e-3);
    CHECK_FALSE(res.left_unsaturated);
    REQUIRE(res.t_converged >= 0.0);
    CHECK(res.t_converged <= bound);
    CHECK(res.max_u <= u_d + 1e-9);
  }
}

TEST_CASE("Theorem 3 decay constant: V positive and decreasing on the whole level set",
          "[controllers]") {
  for (double k0 : {1.0, 2.2, 5.7, 15.0}) {
    const FiniteTimeLyapunov L = finite_time_lyapunov(k0, 0.9);
    INFO("k0 " << k0);
    CHECK(L.valid);
    CHECK(L.c > 0.1);
    // Homogeneity: V(λ^{2−α2} r̃, λ ṽ) = λ^{3−α2} V(r̃, ṽ).
    const double lam = 1.7;
    const Vec2 dr{0.4, -0.2}, dv{0.1, 0.3};
    CHECK(L.V(std::pow(lam, 1.1) * dr, lam * dv) == Approx(std::pow(lam, 2.1) * L.V(dr, dv)));
  }
}
