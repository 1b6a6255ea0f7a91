// Potentials [T21 eq 5-8], formation slots [C20 §III; T21 eq 15-16] and the straight-line
// bang-bang minimum time under quadratic drag [A21 eq 12: Zhang, Chipade & Panagou, ACC 2021].
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "stringnet/controllers/formations.hpp"
#include "stringnet/controllers/min_time.hpp"
#include "stringnet/controllers/potentials.hpp"

using namespace stringnet;
constexpr double pi = std::numbers::pi;

TEST_CASE("blend: sigma is 1 below R_lo, 0 above R_hi, C1 with flat ends [T21 eq 5]",
          "[controllers]") {
  const double lo = 3.0, hi = 7.0;
  CHECK(blend(0.0, lo, hi) == 1.0);
  CHECK(blend(lo, lo, hi) == 1.0);
  CHECK(blend(hi, lo, hi) == 0.0);
  CHECK(blend(10.0, lo, hi) == 0.0);
  CHECK(blend(5.0, lo, hi) == Approx(0.5));
  // The paper's cubic coefficients give the same values.
  const double D3 = std::pow(hi - lo, 3);
  const double A = 2 / D3, B = -3 * (hi + lo) / D3, C = 6 * hi * lo / D3,
               D = hi * hi * (hi - 3 * lo) / D3;
  for (double R = lo; R <= hi; R += 0.25)
    CHECK(blend(R, lo, hi) == Approx(A * R * R * R + B * R * R + C * R + D).margin(1e-12));
  const double h = 1e-6;
  CHECK((blend(lo + h, lo, hi) - 1.0) / h == Approx(0.0).margin(1e-4));
  CHECK((blend(hi - h, lo, hi)) / h == Approx(0.0).margin(1e-4));
  // Monotone decreasing.
  for (double R = lo; R < hi; R += 0.1) CHECK(blend(R + 0.1, lo, hi) <= blend(R, lo, hi));
}

TEST_CASE("saturation and sig^alpha", "[controllers]") {
  CHECK(norm(saturate({3, 4}, 2.0)) == Approx(2.0));
  CHECK(saturate({3, 4}, 10.0) == Vec2{3, 4});
  CHECK(saturate({0, 0}, 1.0) == Vec2{0, 0});
  const Vec2 s = sig({3, 4}, 0.5);
  CHECK(norm(s) == Approx(std::sqrt(5.0)));
  CHECK(s.x / s.y == Approx(0.75));
  CHECK(sig({0, 0}, 0.9) == Vec2{0, 0});
}

TEST_CASE(
    "W potential: minimum ln 2 at R_rest, barrier at both ends, paper's derivative [T21 eq 7]",
    "[controllers]") {
  const double lo = 2.0, rest = 6.0, hi = 15.0;
  const LogBarrierPotential W(lo, rest, hi);
  CHECK(W.value(rest) == Approx(std::log(2.0)));
  CHECK(W.derivative(rest) == Approx(0.0).margin(1e-12));
  CHECK(W.value(lo + 1e-6) > 10.0);
  CHECK(W.value(hi - 1e-6) > 10.0);
  CHECK(W.derivative(4.0) < 0.0);  // repulsive below R̆
  CHECK(W.derivative(9.0) > 0.0);  // attractive above
  const double w0 = lo, w1 = (rest - lo) / (hi - rest), w2 = w1 * hi;
  for (double R : {2.5, 3.0, 5.0, 7.0, 11.0, 14.5}) {
    // T21's printed form: −(w2 − w1 w0) K1 / ((w0 − R)(w1 R − w2) K2).
    const double K1 = (w1 * w1 - 1) * R * R - (2 * w1 * w2 - 2 * w0) * R + w2 * w2 - w0 * w0;
    const double K2 = (w1 * w1 + 1) * R * R - (2 * w1 * w2 + 2 * w0) * R + w2 * w2 + w0 * w0;
    const double paper = -(w2 - w1 * w0) * K1 / ((w0 - R) * (w1 * R - w2) * K2);
    CHECK(W.derivative(R) == Approx(paper).epsilon(1e-9));
    const double h = 1e-6;
    CHECK(W.derivative(R) == Approx((W.value(R + h) - W.value(R - h)) / (2 * h)).epsilon(1e-5));
    CHECK(std::abs(W.clipped_derivative(R, 0.5)) <= 0.5);
  }
}

TEST_CASE("avoidance band only repels and vanishes beyond R_hi", "[controllers]") {
  AvoidanceBand b;
  b.R_contact = 1.0;
  b.R_lo = 3.0;
  b.R_hi = 6.0;
  CHECK(avoidance_term({7, 0}, {0, 0}, b) == Vec2{0, 0});
  for (double R : {1.2, 2.0, 3.0, 4.5, 5.9}) {
    const Vec2 u = avoidance_term({R, 0}, {0, 0}, b);
    CHECK(u.x > 0.0);
    CHECK(u.y == Approx(0.0).margin(1e-12));
  }
  // Damping acts on closing speed only.
  CHECK(avoidance_term({4, 0}, {-1, 0}, b).x > avoidance_term({4, 0}, {0, 0}, b).x);
  CHECK(avoidance_term({4, 0}, {1, 0}, b).x == Approx(avoidance_term({4, 0}, {0, 0}, b).x));
}

TEST_CASE("line, semicircle and circle slots against hand-computed points [C20 §III]",
          "[controllers]") {
  FormationFrame f;
  f.r = {10, 20};
  f.phi = 0.0;
  // Line n = 3, spacing 10: R_l = 0.5(3 − 2l + 1)·10 = 10, 0, −10 along ô(π/2) = (0, 1).
  auto line = formation_slots(FormationShape::line, f, 3, 10.0);
  CHECK(line[0].r.x == Approx(10.0));
  CHECK(line[0].r.y == Approx(30.0));
  CHECK(line[1].r.y == Approx(20.0));
  CHECK(line[2].r.y == Approx(10.0));
  CHECK(line_offset(4, 0, 2.0) == Approx(3.0));
  CHECK(line_offset(4, 3, 2.0) == Approx(-3.0));
  // Semicircle n = 3, ρ = 5: angles π/2, π, 3π/2.
  auto semi = formation_slots(FormationShape::semicircle, f, 3, 5.0);
  CHECK(semi[0].r.x == Approx(10.0));
  CHECK(semi[0].r.y == Approx(25.0));
  CHECK(semi[1].r.x == Approx(5.0));
  CHECK(semi[1].r.y == Approx(20.0));
  CHECK(semi[2].r.y == Approx(15.0));
  // Circle n = 4, ρ = √2, φ = 0: angles π/4, 3π/4, 5π/4, 7π/4.
  auto circ = formation_slots(FormationShape::circle, f, 4, std::sqrt(2.0));
  const Vec2 expect[4] = {{11, 21}, {9, 21}, {9, 19}, {11, 19}};
  for (int l = 0; l < 4; ++l) {
    CHECK(circ[l].r.x == Approx(expect[l].x));
    CHECK(circ[l].r.y == Approx(expect[l].y));
  }
  // Heading φ = π/2 rotates everything by 90°: line slot 1 is on the −x side.
  f.phi = pi / 2;
  CHECK(line_slot(f, 3, 0, 10.0).r.x == Approx(0.0));
  CHECK(circle_slot(f, 4, 0, std::sqrt(2.0)).r.x == Approx(9.0));
  CHECK(circle_slot(f, 4, 0, std::sqrt(2.0)).r.y == Approx(21.0));
}

TEST_CASE("slot velocity and acceleration are the time derivatives of the slot [T21 eq 15-16]",
          "[controllers]") {
  // A frame with r(t) = r0 + v0 t + a t²/2, φ(t) = φ0 + w t + α t²/2.
  const Vec2 r0{3, -2}, v0{1.5, 0.5}, a0{0.2, -0.1};
  const double phi0 = 0.3, w = 0.05, al = 0.01;
  auto frame = [&](double t) {
    FormationFrame f;
    f.r = r0 + t * v0 + 0.5 * t * t * a0;
    f.v = v0 + t * a0;
    f.a = a0;
    f.phi = phi0 + w * t + 0.5 * al * t * t;
    f.phi_dot = w + al * t;
    f.phi_ddot = al;
    return f;
  };
  const double t = 2.0, h = 1e-4;
  for (auto shape : {FormationShape::line, FormationShape::semicircle, FormationShape::circle})
    for (int l = 0; l < 5; ++l) {
      const Slot s = formation_slot(shape, frame(t), 5, l, 40.0);
      const Slot sp = formation_slot(shape, frame(t + h), 5, l, 40.0);
      const Slot sm = formation_slot(shape, frame(t - h), 5, l, 40.0);
      const Vec2 v_fd = (sp.r - sm.r) / (2 * h);
      const Vec2 a_fd = (sp.r - 2.0 * s.r + sm.r) / (h * h);
      CHECK(s.v.x == Approx(v_fd.x).margin(1e-6));
      CHECK(s.v.y == Approx(v_fd.y).margin(1e-6));
      CHECK(s.a.x == Approx(a_fd.x).margin(1e-3));
      CHECK(s.a.y == Approx(a_fd.y).margin(1e-3));
    }
}

namespace {

/// Simulates the 1-D bang-bang of a damped double integrator v̇ = u − C_D|v|v with RK4 until it
/// stops at the goal: +ū while the braking distance is short of the remaining distance, then −ū.
double simulate_bang_bang(double distance_to_go, double v0, double u, double cd, double dt) {
  double x = 0.0, v = v0, t = 0.0;
  bool braking = false;
  const double goal = distance_to_go;
  for (int k = 0; k < 100000000; ++k) {
    const double remaining = goal - x;
    if (!braking && v > 0 && braking_distance(v, u, cd) >= remaining) braking = true;
    double a_cmd = braking ? -u : u;
    // Overshoot handling: when moving away, the optimal move is to brake to rest first.
    if (v < 0) a_cmd = u;
    auto f = [&](double vv) { return a_cmd - cd * std::abs(vv) * vv; };
    const double k1x = v, k1v = f(v);
    const double k2x = v + 0.5 * dt * k1v, k2v = f(v + 0.5 * dt * k1v);
    const double k3x = v + 0.5 * dt * k2v, k3v = f(v + 0.5 * dt * k2v);
    const double k4x = v + dt * k3v, k4v = f(v + dt * k3v);
    const double vn = v + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (braking && vn <= 0.0) {
      // Interpolate the stopping instant inside the step.
      return t + dt * v / (v - vn);
    }
    x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v = vn;
    t += dt;
  }
  return -1;
}

}  // namespace

TEST_CASE("bang-bang minimum time matches a simulated bang-bang run within 1% [A21 eq 12]",
          "[controllers]") {
  const double u = 21.03, cd = 0.2;  // 0.95·ū_d of the reference
  for (double d : {0.5, 5.0, 40.0, 250.0, 900.0}) {
    const double T = min_time_straight(d, u, cd);
    const double sim = simulate_bang_bang(d, 0.0, u, cd, 1e-4);
    INFO("distance " << d);
    CHECK(sim == Approx(T).epsilon(0.01));
    // The profile's switch speed and the closed form of the paper agree.
    const double lambda = std::exp(2 * cd * d);
    const double v_sw = std::sqrt((lambda - 1) * u / ((lambda + 1) * cd));
    CHECK(bang_bang_profile(d, u, cd).v_switch == Approx(v_sw));
    const double vbar = std::sqrt(u / cd);
    // The printed form in double precision only while v_sw/v̄ is not within rounding of 1.
    if (d < 50)
      CHECK(T == Approx((std::atanh(v_sw / vbar) + std::atan(v_sw / vbar)) / std::sqrt(u * cd)));
  }
  // Continuous in the distance (no jump where the robust evaluation takes over).
  for (double d = 1.0; d < 200.0; d += 0.5)
    CHECK(min_time_straight(d + 0.5, u, cd) - min_time_straight(d, u, cd) > 0.0);
  // Far beyond the point where e^{2 C_D ρ̄} overflows: T ≈ ρ̄/v̄ + const, finite.
  const double T5 = min_time_straight(5000.0, u, cd), T6 = min_time_straight(6000.0, u, cd);
  CHECK(std::isfinite(T5));
  CHECK(T6 - T5 == Approx(1000.0 / std::sqrt(u / cd)).epsilon(1e-6));
}

TEST_CASE("bang-bang minimum time with an initial speed (T21 §III-A fn. 3)", "[controllers]") {
  const double u = 21.03, cd = 0.2;
  CHECK(min_time_straight(100.0, 0.0, u, cd) == Approx(min_time_straight(100.0, u, cd)));
  for (double v0 : {2.0, 6.0, 9.0}) {
    for (double d : {20.0, 150.0}) {
      INFO("v0 " << v0 << " d " << d);
      const double T = min_time_straight(d, v0, u, cd);
      CHECK(simulate_bang_bang(d, v0, u, cd, 1e-4) == Approx(T).epsilon(0.01));
      CHECK(T < min_time_straight(d, u, cd));  // moving towards the goal helps
    }
    // Moving away first costs time.
    CHECK(min_time_straight(100.0, -v0, u, cd) > min_time_straight(100.0, u, cd));
  }
  // Too fast to stop: brake past the goal and come back.
  const double s_stop = braking_distance(9.0, u, cd);
  CHECK(min_time_straight(0.5 * s_stop, 9.0, u, cd) ==
        Approx(braking_time(9.0, u, cd) + min_time_straight(0.5 * s_stop, u, cd)));
}
